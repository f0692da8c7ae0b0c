# test_safire: the DEM engine of examples/safire (headers there; scene loading and the engines
# compiled once in the safire_engines object library, cmake/SafireEngines.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/SafireEngines.cmake)
target_link_libraries(${_name} PRIVATE safire_engines)

find_package(benchmark REQUIRED)
# Every bench/*.cpp is one Google Benchmark program named bench_<file>.
file(GLOB _cohesive_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src IN LISTS _cohesive_bench_sources)
    get_filename_component(_stem ${_src} NAME_WE)
    add_executable(bench_${_stem} ${_src})
    target_link_libraries(bench_${_stem} PRIVATE cohesive::cohesive cohesive_warnings
                          benchmark::benchmark)
    target_include_directories(bench_${_stem} PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
endforeach()
# The program that writes the table's data header lives beside it.
add_executable(bench_tabulated_exact_generate
               ${PROJECT_SOURCE_DIR}/include/cohesive/bridge/liquid/detail/tabulated_exact_generate.cpp)
target_link_libraries(bench_tabulated_exact_generate PRIVATE cohesive::cohesive cohesive_warnings)

# The exact Laplace-Young solver held to its recorded bridges (bridge_exact_check.cpp, ~4 s).
add_test(NAME bridge_exact_check
         COMMAND bench_bridge_exact_check check ${CMAKE_CURRENT_SOURCE_DIR}/bridge_exact_reference.csv)
set_tests_properties(bridge_exact_check PROPERTIES LABELS "bridge")

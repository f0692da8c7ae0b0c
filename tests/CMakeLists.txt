find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main for every test program. Our warning flags reach the tests (INTERFACE) but not
# Catch2's own implementation: under the sanitizers GCC 12 reports false maybe-uninitialized
# warnings inside libstdc++'s <regex>, which Catch2's main instantiates.
add_library(cohesive_catch_main STATIC support/catch_main.cpp)
target_link_libraries(cohesive_catch_main PUBLIC Catch2::Catch2 cohesive::cohesive
                      INTERFACE cohesive_warnings)
target_include_directories(cohesive_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
# Catch2's runner is not code under test: built at -O1 without debug information or sanitizer
# instrumentation, it compiles in 15 s instead of 20 s (Release) and 120 s (ASan + UBSan -O2 -g).
# The tests' own copies of Catch2's inline functions stay instrumented.
target_compile_options(cohesive_catch_main
                       PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-O1 -g0 -fno-sanitize=all>)

# Every folder below tests/ that holds .cpp files becomes one test program, named after its path
# (tests/bridge/liquid -> test_bridge_liquid), so a new folder needs no edit here.
file(GLOB_RECURSE _cohesive_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER _cohesive_test_sources EXCLUDE REGEX "/(support|consumer)/")
set(_cohesive_test_dirs "")
foreach(_src IN LISTS _cohesive_test_sources)
    get_filename_component(_dir ${_src} DIRECTORY)
    list(APPEND _cohesive_test_dirs ${_dir})
endforeach()
list(REMOVE_DUPLICATES _cohesive_test_dirs)
foreach(_dir IN LISTS _cohesive_test_dirs)
    file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${_dir})
    string(REPLACE "/" "_" _name "test_${_rel}")
    file(GLOB _sources CONFIGURE_DEPENDS ${_dir}/*.cpp)
    add_executable(${_name} ${_sources})
    target_link_libraries(${_name} PRIVATE cohesive_catch_main)
    # For tests that read the shipped scenes and data files.
    target_compile_definitions(${_name} PRIVATE COHESIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # A folder may add its own dependencies (e.g. toml++ for the driver) in deps.cmake.
    if(EXISTS ${_dir}/deps.cmake)
        include(${_dir}/deps.cmake)
    endif()
    catch_discover_tests(${_name} TEST_PREFIX "${_rel}: " PROPERTIES LABELS "${_rel}")
endforeach()

# No test name may hold ';' (catch_discover_tests would split it and the test would not run).
add_test(NAME lint_test_names
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_test_names.cmake)
set_tests_properties(lint_test_names PROPERTIES LABELS "lint")

# Every public header compiles on its own: one translation unit per header.
if(COHESIVE_HEADER_CHECK)
    file(GLOB_RECURSE _cohesive_headers CONFIGURE_DEPENDS
         RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/cohesive/*.hpp)
    set(_header_tus "")
    foreach(_h IN LISTS _cohesive_headers)
        string(MAKE_C_IDENTIFIER ${_h} _id)
        set(_tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp)
        file(CONFIGURE OUTPUT ${_tu} CONTENT "#include <${_h}>\n#include <${_h}> // include guard\n")
        list(APPEND _header_tus ${_tu})
    endforeach()
    add_library(cohesive_header_check OBJECT ${_header_tus})
    target_link_libraries(cohesive_header_check PRIVATE cohesive::cohesive cohesive_warnings)
    add_test(NAME header_check
             COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target cohesive_header_check)
    set_tests_properties(header_check PROPERTIES LABELS "no-sanitizer;packaging" RUN_SERIAL ON)
endif()

# The installed package works for a separate project: install into a scratch prefix, then
# configure and build tests/consumer against it with find_package(cohesive CONFIG REQUIRED).
add_test(NAME packaging_find_package
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -DMODE=find_package -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
add_test(NAME packaging_add_subdirectory
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_sub
                 -DMODE=add_subdirectory -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(packaging_find_package packaging_add_subdirectory
                     PROPERTIES LABELS "no-sanitizer;packaging" RUN_SERIAL ON)

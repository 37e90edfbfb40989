# Tests by module: predictor/, dem/, fem/, training/, common/, cli/ (the executable end to end).
# The tier is the ctest label: ctest -L unit | verification | regression. Each test executable
# is one GoogleTest binary linked to the libraries its tests use and GTest, nothing else (the
# predictor's to the embeddable library alone).
include(GoogleTest)

# Shared helpers of the tests (temporary folders, child processes, synthetic data).
set(suffusion_test_support ${CMAKE_CURRENT_SOURCE_DIR}/support)

# suffusion_test(NAME TIER SOURCES file... LIBRARIES target... [PROPERTIES ctest properties...]):
# the tests of one executable, labelled by their tier and run from the repository root. In a
# directory whose suffusion_extra_labels holds "sanitized", the sanitized tier builds and runs
# them too.
function(suffusion_test name tier)
  cmake_parse_arguments(PARSE_ARGV 2 test "" "" "SOURCES;LIBRARIES;PROPERTIES")
  add_executable(${name} ${test_SOURCES})
  target_link_libraries(${name} PRIVATE ${test_LIBRARIES} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${suffusion_test_support})
  suffusion_warnings(${name})
  if("sanitized" IN_LIST suffusion_extra_labels)
    set_property(GLOBAL APPEND PROPERTY suffusion_sanitized_targets ${name})
  endif()
  # One label (gtest_discover_tests cannot pass a list): "unit-sanitized" is matched by both
  # `ctest -L unit` and `ctest -L sanitized` (-L takes a regular expression).
  set(label ${tier})
  if("sanitized" IN_LIST suffusion_extra_labels)
    set(label ${tier}-sanitized)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${test_PROPERTIES}
                       WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(predictor)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(training)
add_subdirectory(monitor)
add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(fuzz)

# What the sanitized tier builds (scripts/run-sanitized-tests.sh): the executables of the tests
# labelled sanitized.
get_property(sanitized_targets GLOBAL PROPERTY suffusion_sanitized_targets)
add_custom_target(sanitized_tests)
add_dependencies(sanitized_tests ${sanitized_targets})

# The include rules of the dependency direction (the link rules stop the configure instead).
add_test(NAME architecture_include_rules COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_rules.sh
                                                  ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_include_rules PROPERTIES LABELS unit)

# Benchmarks (Google Benchmark): built with the tests, run by hand, never by ctest.
add_executable(run_file_bench bench/run_file_bench.cpp)
target_link_libraries(run_file_bench PRIVATE suffusion::common hdf5::hdf5 benchmark::benchmark)
target_include_directories(run_file_bench PRIVATE support)
suffusion_warnings(run_file_bench)

add_executable(predictor_bench bench/predictor_bench.cpp)
target_link_libraries(predictor_bench PRIVATE suffusion::predictor benchmark::benchmark)
suffusion_warnings(predictor_bench)
add_executable(monitor_bench bench/monitor_bench.cpp)
target_link_libraries(monitor_bench PRIVATE suffusion::monitor benchmark::benchmark)
suffusion_warnings(monitor_bench)

add_executable(erosion_fit_bench bench/erosion_fit_bench.cpp)
target_link_libraries(erosion_fit_bench PRIVATE suffusion::training benchmark::benchmark)
target_include_directories(erosion_fit_bench PRIVATE support)
suffusion_warnings(erosion_fit_bench)

add_executable(cfd_coupling_bench bench/cfd_coupling_bench.cpp)
target_link_libraries(cfd_coupling_bench PRIVATE suffusion::dem)
suffusion_warnings(cfd_coupling_bench)
add_executable(dem_bench bench/dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE suffusion::dem)
target_include_directories(dem_bench PRIVATE bench)
suffusion_warnings(dem_bench)
add_executable(compress_packing bench/packing/compress_packing.cpp)
target_link_libraries(compress_packing PRIVATE suffusion::dem)
target_include_directories(compress_packing PRIVATE bench)
suffusion_warnings(compress_packing)
add_executable(tile_packing bench/packing/tile_packing.cpp)
target_link_libraries(tile_packing PRIVATE Eigen3::Eigen)
target_include_directories(tile_packing PRIVATE bench)
suffusion_warnings(tile_packing)

add_executable(fem_newton_bench bench/fem_newton_bench.cpp)
# UMFPACK (SuiteSparse) is only compared here.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
target_include_directories(fem_newton_bench SYSTEM PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(fem_newton_bench PRIVATE suffusion::fem benchmark::benchmark ${UMFPACK_LIBRARY})
suffusion_warnings(fem_newton_bench)
add_executable(fem_erosion_bench bench/fem_erosion_bench.cpp)
target_include_directories(fem_erosion_bench SYSTEM PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(fem_erosion_bench PRIVATE suffusion::fem benchmark::benchmark ${UMFPACK_LIBRARY})
suffusion_warnings(fem_erosion_bench)

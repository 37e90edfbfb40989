cmake_minimum_required(VERSION 3.22)
# The one version of the product: the CLI, the run files and the predictor library (its header
# macros, SONAME, pkg-config file and CMake package) all take it from here.
project(suffusion VERSION 0.2.0 LANGUAGES C CXX
        DESCRIPTION "Prediction of internal erosion (suffusion) in gap-graded soils")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SUFFUSION_WERROR "Treat compiler warnings as errors" OFF)
option(SUFFUSION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUFFUSION_BUILD_TESTS "Build the test suite" ON)
option(SUFFUSION_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(SUFFUSION_WITH_MPI "Spread train sweep over MPI ranks when MPI is found" ON)
# The predictor library alone, for packaging and devices (docs/embedded.md): it needs only Eigen.
option(SUFFUSION_PREDICTOR_ONLY "Build only the embeddable predictor library" OFF)
option(SUFFUSION_PREDICTOR_SHARED
       "Build the predictor as a shared library (with SUFFUSION_PREDICTOR_ONLY)" OFF)
option(SUFFUSION_EMBEDDED
       "Build the predictor without exceptions and RTTI (with SUFFUSION_PREDICTOR_ONLY)" OFF)
# The C++ parts of the product link the predictor's C++ API, which a shared predictor hides
# and which rejects bad input with exceptions.
if((SUFFUSION_PREDICTOR_SHARED OR SUFFUSION_EMBEDDED) AND NOT SUFFUSION_PREDICTOR_ONLY)
  message(FATAL_ERROR "SUFFUSION_PREDICTOR_SHARED and SUFFUSION_EMBEDDED build the C ABI's "
                      "library: configure them with -DSUFFUSION_PREDICTOR_ONLY=ON")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)
include(Dependencies)
include(GitDescribe)
include(DependencyRules)

# Eigen's SSE packets for objects not 16-byte aligned (Vector3d, Matrix3d) cost more in
# shuffles and broadcasts than they save: the DEM force loop, all 3-vectors, runs 27 % faster
# in scalar code (docs/dem.md). Aligned and dynamic-size objects keep their packets. Set for
# every target alike, as Eigen's inline code must not differ between translation units.
add_compile_definitions(EIGEN_UNALIGNED_VECTORIZE=0)

# The debug checks of invariants (predictor/include/suffusion/assert.hpp) in Debug builds.
add_compile_definitions($<$<CONFIG:Debug>:SUFFUSION_ENABLE_ASSERTS>)
if(SUFFUSION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SUFFUSION_ENABLE_ASSERTS)  # and in a sanitized build of any type
endif()
# Everything instrumented for libFuzzer's coverage and checked by ASan and UBSan; the fuzz
# targets link libFuzzer's main (tests/fuzz/CMakeLists.txt).
if(SUFFUSION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SUFFUSION_FUZZ needs clang (the fuzz preset sets it): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SUFFUSION_ENABLE_ASSERTS)
  # A call's step budget of 10^4 (10^6 in a product build): the fuzzer spends its time on states,
  # not on calls that run to the budget (which CApi.ACallTooFarAheadIsRefusedAndChangesNothing
  # tests at the product's).
  add_compile_definitions(SUFFUSION_MAX_STEPS_PER_CALL=10000L)
endif()

add_subdirectory(predictor)
if(SUFFUSION_PREDICTOR_ONLY)
  suffusion_check_dependency_rules()
  return()
endif()
add_subdirectory(common)
add_subdirectory(predictor/files)
add_subdirectory(dem_ref)
add_subdirectory(fem_ref)
add_subdirectory(training)
add_subdirectory(monitor)
add_subdirectory(apps)
suffusion_check_dependency_rules()

if(SUFFUSION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# A C project that finds the installed predictor with find_package.
cmake_minimum_required(VERSION 3.22)
project(suffusion_consumer LANGUAGES C CXX)
# The version the test expects; a consumer would name the one it was written for, e.g. 0.2.
set(SUFFUSION_EXPECTED_VERSION "" CACHE STRING "the exact version of suffusion to find")
find_package(suffusion ${SUFFUSION_EXPECTED_VERSION} EXACT REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE suffusion::predictor)
# The dam consumer, built where the folder of its parameter set's C header (dam_params.h, from
# `suffusion export --c-header`) is given: installed_consumer.sh gives it.
set(SUFFUSION_DAM_PARAMS_DIR "" CACHE PATH "the folder of dam_params.h")
if(SUFFUSION_DAM_PARAMS_DIR)
  add_executable(dam_consumer dam_consumer.c)
  target_include_directories(dam_consumer PRIVATE ${SUFFUSION_DAM_PARAMS_DIR})
  target_link_libraries(dam_consumer PRIVATE suffusion::predictor)
endif()

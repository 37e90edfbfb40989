# A C project that finds the installed predictor with find_package.
cmake_minimum_required(VERSION 3.22)
project(suffusion_consumer LANGUAGES C CXX)
# The version the test expects; a consumer would name the one it was written for, e.g. 0.2.
set(SUFFUSION_EXPECTED_VERSION "" CACHE STRING "the exact version of suffusion to find")
find_package(suffusion ${SUFFUSION_EXPECTED_VERSION} EXACT REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE suffusion::predictor)

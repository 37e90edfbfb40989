# A C project that finds the installed predictor with find_package.
cmake_minimum_required(VERSION 3.22)
project(suffusion_consumer LANGUAGES C CXX)
find_package(suffusion 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE suffusion::predictor)

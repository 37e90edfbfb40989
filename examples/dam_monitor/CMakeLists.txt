# The dam monitor example, built against an installed suffusion package:
#   cmake -S examples/dam_monitor -B build-dam-monitor -DCMAKE_PREFIX_PATH=/opt/suffusion \
#         -DDAM_PARAMS_DIR=/path/to/the/folder/of/dam_params.h
#   cmake --build build-dam-monitor
# (README.md: dam_params.h is `suffusion export configs/params/dam-coarse.toml --c-header`.)
cmake_minimum_required(VERSION 3.22)
# CXX: the static predictor is C++ inside, so its program links as C++ (its runtime comes along).
project(suffusion_dam_monitor LANGUAGES C CXX)
find_package(suffusion REQUIRED)
set(DAM_PARAMS_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE PATH "the folder of dam_params.h")
if(NOT EXISTS "${DAM_PARAMS_DIR}/dam_params.h")
  message(FATAL_ERROR "no dam_params.h in DAM_PARAMS_DIR (${DAM_PARAMS_DIR}); make it with "
                      "`suffusion export configs/params/dam-coarse.toml --c-header -o dam_params.h`")
endif()
add_executable(dam_monitor dam_monitor.c)
set_target_properties(dam_monitor PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(dam_monitor PRIVATE "${DAM_PARAMS_DIR}")
target_link_libraries(dam_monitor PRIVATE suffusion::predictor)

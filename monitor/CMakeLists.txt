# monitor: `suffusion monitor`'s parts apart from the CLI. The alarms (alarms.hpp) are pure
# logic on the filter's assessments: they link nothing of ours, GSL only for the chi-square band.
add_library(suffusion_monitor
  src/alarms.cpp
  src/chi_square.cpp
)
add_library(suffusion::monitor ALIAS suffusion_monitor)
target_include_directories(suffusion_monitor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(suffusion_monitor PRIVATE GSL::gsl)
suffusion_warnings(suffusion_monitor)

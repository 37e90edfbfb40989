# training: calibration of the laws in predictor/ to reference runs.
add_library(suffusion_training
  src/critical_state_fit.cpp
  src/erosion_calibration.cpp
  src/erosion_fit.cpp
  src/least_squares.cpp
  src/replicate_mean.cpp
  src/run_cases.cpp
)
add_library(suffusion::training ALIAS suffusion_training)
target_include_directories(suffusion_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(suffusion_training PUBLIC suffusion::predictor suffusion::common PRIVATE NLopt::nlopt GSL::gsl)
suffusion_warnings(suffusion_training)

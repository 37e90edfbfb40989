# The training pipeline: least squares, replicate means, the erosion and critical-state fits,
# the calibration (bootstrap, cross-validation).
suffusion_test(least_squares_test unit SOURCES least_squares_test.cpp LIBRARIES suffusion::training)
suffusion_test(replicate_mean_test unit SOURCES replicate_mean_test.cpp LIBRARIES suffusion::training)
suffusion_test(erosion_fit_test verification SOURCES erosion_fit_test.cpp
               LIBRARIES suffusion::training suffusion::common)
suffusion_test(critical_state_fit_test verification SOURCES critical_state_fit_test.cpp LIBRARIES suffusion::training)
suffusion_test(erosion_calibration_test verification SOURCES erosion_calibration_test.cpp
               LIBRARIES suffusion::training)
suffusion_test(dam_fit_test verification SOURCES dam_fit_test.cpp LIBRARIES suffusion::training)

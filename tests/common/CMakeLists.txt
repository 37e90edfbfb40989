# The common layer: scene configs, progress, run files, and a run file's checkpoint surviving
# SIGKILL at random moments.

# The embeddable predictor and the readers of every input: also run under ASan and UBSan by
# scripts/run-tests.sh (label sanitized, the asan preset).
set(suffusion_extra_labels sanitized)
suffusion_test(config_errors_test unit SOURCES config_errors_test.cpp
               LIBRARIES suffusion::element_files suffusion::dem_scene)
suffusion_test(scene_input_limits_test unit SOURCES scene_input_limits_test.cpp
               LIBRARIES suffusion::element_files)
suffusion_test(scene_binding_test unit SOURCES scene_binding_test.cpp LIBRARIES suffusion::common)
suffusion_test(progress_test unit SOURCES progress_test.cpp LIBRARIES suffusion::common)
suffusion_test(parameter_file_round_trip_test unit SOURCES parameter_file_round_trip_test.cpp
               LIBRARIES suffusion::element_files)
suffusion_test(run_file_test verification SOURCES run_file_test.cpp LIBRARIES suffusion::common hdf5::hdf5 ZLIB::ZLIB)
target_compile_definitions(run_file_test PRIVATE SUFFUSION_H5PY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/read_run_file.py")

add_executable(checkpoint_crash_writer checkpoint_crash_writer.cpp)
target_link_libraries(checkpoint_crash_writer PRIVATE suffusion::common)
target_include_directories(checkpoint_crash_writer PRIVATE ${suffusion_test_support})
suffusion_warnings(checkpoint_crash_writer)
suffusion_test(checkpoint_crash_test verification SOURCES checkpoint_crash_test.cpp
               LIBRARIES suffusion::common hdf5::hdf5)
target_compile_definitions(checkpoint_crash_test PRIVATE SUFFUSION_CRASH_WRITER="$<TARGET_FILE:checkpoint_crash_writer>")
add_dependencies(checkpoint_crash_test checkpoint_crash_writer)
# Dam parameter files, with the dam model's test set (tests/predictor/dam_test_params.hpp).
suffusion_test(dam_params_file_test unit SOURCES dam_params_file_test.cpp LIBRARIES suffusion::element_files)
target_include_directories(dam_params_file_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/predictor)

# Tests: ctest -L unit | verification | regression. Each executable is one GoogleTest binary.
include(GoogleTest)

function(suffusion_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE suffusion::common GTest::gtest_main)
  target_include_directories(${name} PRIVATE support)
  suffusion_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label}
                       WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

suffusion_test(config_errors_test unit unit/config_errors_test.cpp)
suffusion_test(gradient_schedule_test unit unit/gradient_schedule_test.cpp)
target_link_libraries(gradient_schedule_test PRIVATE suffusion::predictor)
suffusion_test(progress_test unit unit/progress_test.cpp)

suffusion_test(erosion_laws_test unit unit/erosion_laws_test.cpp)
target_link_libraries(erosion_laws_test PRIVATE suffusion::predictor)
suffusion_test(erosion_derivatives_test verification verification/erosion_derivatives_test.cpp)
target_link_libraries(erosion_derivatives_test PRIVATE suffusion::predictor)

suffusion_test(critical_state_test unit unit/critical_state_test.cpp)
target_link_libraries(critical_state_test PRIVATE suffusion::predictor)
suffusion_test(drained_triaxial_test verification verification/drained_triaxial_test.cpp)
target_link_libraries(drained_triaxial_test PRIVATE suffusion::predictor)

suffusion_test(element_model_test verification verification/element_model_test.cpp)
target_link_libraries(element_model_test PRIVATE suffusion::predictor_cvode)

suffusion_test(c_api_test unit unit/c_api_test.cpp)
target_link_libraries(c_api_test PRIVATE suffusion::predictor)
target_compile_definitions(c_api_test PRIVATE SUFFUSION_PROJECT_VERSION="${PROJECT_VERSION}")
suffusion_test(parameter_tables_test unit unit/parameter_tables_test.cpp)
target_link_libraries(parameter_tables_test PRIVATE suffusion::predictor)
suffusion_test(parameter_file_round_trip_test unit unit/parameter_file_round_trip_test.cpp)
suffusion_test(stress_readings_test verification verification/stress_readings_test.cpp)
target_link_libraries(stress_readings_test PRIVATE suffusion::predictor)

# Not in the asan preset: interposing malloc conflicts with the sanitizers' allocator, and the
# installed library of a sanitizer build needs the sanitizer runtime in its consumer too.
if(NOT SUFFUSION_SANITIZE)
  suffusion_test(c_api_alloc_test verification verification/c_api_alloc_test.cpp
                 support/allocation_counter.cpp)
  target_link_libraries(c_api_alloc_test PRIVATE suffusion::predictor)
  suffusion_test(cvode_alloc_test verification verification/cvode_alloc_test.cpp
                 support/allocation_counter.cpp)
  target_link_libraries(cvode_alloc_test PRIVATE suffusion::predictor_cvode)
  # This build's static predictor beside the predictor alone built again with this build's
  # compiler, as a shared library and without exceptions and RTTI (seconds on both cores:
  # docs/embedded.md).
  set(predictor_alone_options
      -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
      -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  add_test(NAME predictor_installed_c_consumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_consumer.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION} shared ${predictor_alone_options})
  add_test(NAME predictor_installed_c_consumer_embedded
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_consumer.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION} embedded ${predictor_alone_options})
  set_tests_properties(predictor_installed_c_consumer predictor_installed_c_consumer_embedded
                       PROPERTIES LABELS verification TIMEOUT 300 PROCESSORS 2)
endif()

suffusion_test(thesis_laboratory_test verification verification/thesis_laboratory_test.cpp)
target_link_libraries(thesis_laboratory_test PRIVATE suffusion::predictor)
suffusion_test(thesis_cases_test verification verification/thesis_cases_test.cpp)
target_link_libraries(thesis_cases_test PRIVATE suffusion::predictor_cvode)

suffusion_test(dem_contact_test verification verification/dem_contact_test.cpp)
target_link_libraries(dem_contact_test PRIVATE suffusion::dem)
suffusion_test(dem_lanes_test verification verification/dem_lanes_test.cpp)
target_link_libraries(dem_lanes_test PRIVATE suffusion::dem)
suffusion_test(dem_neighbor_list_test verification verification/dem_neighbor_list_test.cpp)
target_link_libraries(dem_neighbor_list_test PRIVATE suffusion::dem)
suffusion_test(dem_analysis_test verification verification/dem_analysis_test.cpp)
target_link_libraries(dem_analysis_test PRIVATE suffusion::dem)
suffusion_test(erosion_measures_test unit unit/erosion_measures_test.cpp)
target_link_libraries(erosion_measures_test PRIVATE suffusion::dem)
suffusion_test(cfd_seepage_test verification verification/cfd_seepage_test.cpp)
target_link_libraries(cfd_seepage_test PRIVATE suffusion::dem)
suffusion_test(least_squares_test unit unit/least_squares_test.cpp)
target_link_libraries(least_squares_test PRIVATE suffusion::training)
suffusion_test(replicate_mean_test unit unit/replicate_mean_test.cpp)
target_link_libraries(replicate_mean_test PRIVATE suffusion::training)
suffusion_test(erosion_fit_test verification verification/erosion_fit_test.cpp)
target_link_libraries(erosion_fit_test PRIVATE suffusion::training)
suffusion_test(critical_state_fit_test verification verification/critical_state_fit_test.cpp)
target_link_libraries(critical_state_fit_test PRIVATE suffusion::training)
suffusion_test(erosion_calibration_test verification verification/erosion_calibration_test.cpp)
target_link_libraries(erosion_calibration_test PRIVATE suffusion::training)
suffusion_test(cfd_navier_stokes_test verification verification/cfd_navier_stokes_test.cpp)
target_link_libraries(cfd_navier_stokes_test PRIVATE suffusion::dem)
suffusion_test(dem_preparation_test verification verification/dem_preparation_test.cpp)
target_link_libraries(dem_preparation_test PRIVATE suffusion::dem)
suffusion_test(dem_restart_test verification verification/dem_restart_test.cpp)
target_link_libraries(dem_restart_test PRIVATE suffusion::dem)
target_compile_definitions(dem_restart_test PRIVATE
  SUFFUSION_VTP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/verification/read_vtp.py")
add_executable(dem_threads_test verification/dem_threads_test.cpp)
target_link_libraries(dem_threads_test PRIVATE suffusion::dem GTest::gtest_main)
suffusion_warnings(dem_threads_test)
gtest_discover_tests(dem_threads_test PROPERTIES LABELS verification RUN_SERIAL TRUE
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)

suffusion_test(run_file_test verification verification/run_file_test.cpp)
target_link_libraries(run_file_test PRIVATE hdf5::hdf5)
target_compile_definitions(run_file_test PRIVATE
  SUFFUSION_H5PY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/verification/read_run_file.py")

add_executable(checkpoint_crash_writer verification/checkpoint_crash_writer.cpp)
target_link_libraries(checkpoint_crash_writer PRIVATE suffusion::common)
target_include_directories(checkpoint_crash_writer PRIVATE support)
suffusion_warnings(checkpoint_crash_writer)
suffusion_test(checkpoint_crash_test verification verification/checkpoint_crash_test.cpp)
target_compile_definitions(checkpoint_crash_test PRIVATE
  SUFFUSION_CRASH_WRITER="$<TARGET_FILE:checkpoint_crash_writer>")
target_link_libraries(checkpoint_crash_test PRIVATE hdf5::hdf5)
add_dependencies(checkpoint_crash_test checkpoint_crash_writer)

suffusion_test(cli_test regression regression/cli_test.cpp)
target_compile_definitions(cli_test PRIVATE SUFFUSION_CLI="$<TARGET_FILE:suffusion>"
                                            SUFFUSION_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test suffusion)
suffusion_test(fem_cli_test regression regression/fem_cli_test.cpp)
target_compile_definitions(fem_cli_test PRIVATE SUFFUSION_CLI="$<TARGET_FILE:suffusion>")
target_link_libraries(fem_cli_test PRIVATE Eigen3::Eigen hdf5::hdf5)
add_dependencies(fem_cli_test suffusion)
suffusion_test(dem_cli_test regression regression/dem_cli_test.cpp)
target_compile_definitions(dem_cli_test PRIVATE SUFFUSION_CLI="$<TARGET_FILE:suffusion>")
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(dem_cli_test PRIVATE SUFFUSION_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(dem_cli_test suffusion)

# The golden tier: five run files bit for bit against tests/golden (about 70 s). Optimised
# builds only: the sanitizer preset's debug build takes minutes for the DEM runs.
if(NOT SUFFUSION_SANITIZE)
  add_test(NAME golden_run_files_bit_identical
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh $<TARGET_FILE:suffusion>)
  set_tests_properties(golden_run_files_bit_identical PROPERTIES LABELS regression TIMEOUT 600)
endif()

# The long checks (label long: `ctest --preset long`, scripts/run-long-checks.sh), outside the
# test suite: each runs minutes of reference runs at fidelity 4, the lowest at which the mass loss
# settles. The final mass loss of T1 settles between fidelities 4 and 8 (2 seeds each) to 2 %
# absolute; `report fidelity` exits 1 beyond it.
add_test(NAME long_t1_final_mass_loss_settles_between_fidelities_4_and_8
         COMMAND suffusion report fidelity configs/scenes/rve/t1-d0-cp50.toml --fidelities 4,8 --seeds 2
                 --tolerance 0.02 --processes 2
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Three of the thesis' trends (§6.2.2, §3.3.3) on 3 seeds: each holds when its difference in the
# thesis' direction exceeds its standard error; `report trends --check` exits 1 otherwise. The
# levelling off of the loss at high gradients is judged on each sample run from 3 starts, since
# one run of it moves by as much as the effect when its start moves a little (about 34 minutes).
# The stress-state trends of the mass loss are not reproduced at fidelity 4: docs/cfd.md, "The
# thesis' trends".
add_test(NAME long_mass_loss_rises_with_the_gradient_at_fidelity_4
         COMMAND suffusion report trends --trend gradient --fidelity 4 --seeds 3 --processes 2
                 --check --out-dir ${CMAKE_CURRENT_BINARY_DIR}/long-checks
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME long_mass_loss_levels_off_at_high_gradients_at_fidelity_4
         COMMAND suffusion report trends --trend levels-off --fidelity 4 --seeds 3 --starts 3 --processes 2
                 --check --out-dir ${CMAKE_CURRENT_BINARY_DIR}/long-checks
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME long_critical_gradient_rises_with_the_confining_stress_at_fidelity_4
         COMMAND suffusion report trends --trend critical-gradient --fidelity 4 --seeds 3 --processes 2
                 --check --out-dir ${CMAKE_CURRENT_BINARY_DIR}/long-checks
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(long_t1_final_mass_loss_settles_between_fidelities_4_and_8
                     long_mass_loss_rises_with_the_gradient_at_fidelity_4
                     long_mass_loss_levels_off_at_high_gradients_at_fidelity_4
                     long_critical_gradient_rises_with_the_confining_stress_at_fidelity_4
                     PROPERTIES LABELS long TIMEOUT 5400 PROCESSORS 2 RUN_SERIAL TRUE)

# The embedded predictor cross-compiled for aarch64 prints, under QEMU, the outputs of x86-64 to
# the last digit (scripts/cross-aarch64.sh, under a minute; docs/embedded.md). A long check as
# it installs a cross compiler.
add_test(NAME long_predictor_on_aarch64_prints_the_x86_64_outputs
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/cross-aarch64.sh
                 -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
                 -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
set_tests_properties(long_predictor_on_aarch64_prints_the_x86_64_outputs
                     PROPERTIES LABELS long TIMEOUT 900 PROCESSORS 2 RUN_SERIAL TRUE)

# Benchmarks (Google Benchmark): built with the tests, run by hand, never by ctest.
add_executable(run_file_bench bench/run_file_bench.cpp)
target_link_libraries(run_file_bench PRIVATE suffusion::common hdf5::hdf5 benchmark::benchmark)
target_include_directories(run_file_bench PRIVATE support)
suffusion_warnings(run_file_bench)

add_executable(predictor_bench bench/predictor_bench.cpp)
target_link_libraries(predictor_bench PRIVATE suffusion::predictor benchmark::benchmark)
suffusion_warnings(predictor_bench)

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

suffusion_test(fem_element_test unit unit/fem_element_test.cpp)
target_link_libraries(fem_element_test PRIVATE suffusion::fem)
suffusion_test(fem_mumps_lu_test unit unit/fem_mumps_lu_test.cpp)
target_link_libraries(fem_mumps_lu_test PRIVATE suffusion::fem)
suffusion_test(fem_gmres_test unit unit/fem_gmres_test.cpp)
target_link_libraries(fem_gmres_test PRIVATE suffusion::fem)
suffusion_test(fem_critical_state_skeleton_test verification verification/fem_critical_state_skeleton_test.cpp)
target_link_libraries(fem_critical_state_skeleton_test PRIVATE suffusion::fem)
suffusion_test(fem_erosion_element_test unit unit/fem_erosion_element_test.cpp)
target_link_libraries(fem_erosion_element_test PRIVATE suffusion::fem)
suffusion_test(fem_erosion_test verification verification/fem_erosion_test.cpp)
target_link_libraries(fem_erosion_test PRIVATE suffusion::fem)
suffusion_test(fem_consolidation_test verification verification/fem_consolidation_test.cpp)
target_link_libraries(fem_consolidation_test PRIVATE suffusion::fem)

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
suffusion_test(fem_gmsh_test unit unit/fem_gmsh_test.cpp)
target_link_libraries(fem_gmsh_test PRIVATE suffusion::fem)
suffusion_test(fem_block_mesh_test unit unit/fem_block_mesh_test.cpp)
target_link_libraries(fem_block_mesh_test PRIVATE suffusion::fem)
suffusion_test(fem_xdmf_test verification verification/fem_xdmf_test.cpp)
target_link_libraries(fem_xdmf_test PRIVATE suffusion::fem)

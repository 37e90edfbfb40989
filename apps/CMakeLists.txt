# The single `suffusion` command line tool: parses arguments and calls the libraries.
add_executable(suffusion
  suffusion/main.cpp
  suffusion/cmd_check.cpp
  suffusion/cmd_dem.cpp
  suffusion/cmd_export.cpp
  suffusion/cmd_fem.cpp
  suffusion/fem_run.cpp
  suffusion/cmd_info.cpp
  suffusion/cmd_keys.cpp
  suffusion/chart.cpp
  suffusion/cmd_predict.cpp
  suffusion/cmd_report.cpp
  suffusion/cmd_train.cpp
  suffusion/params_text.cpp
  suffusion/train_fit.cpp
  suffusion/train_fit_critical_state.cpp
  suffusion/train_report.cpp
  suffusion/sweep_cases.cpp
  suffusion/train_sweep.cpp
  suffusion/element_run.cpp
  suffusion/report_rve.cpp
  suffusion/report_fidelity.cpp
  suffusion/report_trends.cpp
  suffusion/rve_runs.cpp
  suffusion/scene_summary.cpp
)
if(MPI_C_FOUND)
  target_sources(suffusion PRIVATE suffusion/sweep_mpi.cpp)
  # Linked ahead of fem_ref: the sequential MUMPS there carries stand-ins for MPI_Init,
  # MPI_Comm_rank, MPI_Finalize and MPI_Wtime, and the sweep's calls must reach the real ones.
  target_link_libraries(suffusion PRIVATE MPI::MPI_C)
  # The C API only: the deprecated C++ bindings of Open MPI and MPICH are not linked.
  target_compile_definitions(suffusion PRIVATE SUFFUSION_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
target_link_libraries(suffusion PRIVATE suffusion::common suffusion::dem_run suffusion::fem suffusion::predictor_cvode suffusion::training
                                        CLI11::CLI11)
target_compile_definitions(suffusion PRIVATE SUFFUSION_VERSION="${PROJECT_VERSION}")
suffusion_warnings(suffusion)

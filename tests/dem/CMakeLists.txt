# The DEM reference solver and its CFD coupling: contacts, lanes, neighbour lists, analysis,
# sample preparation, checkpoint and restart, threads, the fluid solvers, the erosion measures.
suffusion_test(dem_contact_test verification SOURCES dem_contact_test.cpp LIBRARIES suffusion::dem)
suffusion_test(dem_lanes_test verification SOURCES dem_lanes_test.cpp LIBRARIES suffusion::dem)
suffusion_test(dem_neighbor_list_test verification SOURCES dem_neighbor_list_test.cpp LIBRARIES suffusion::dem)
suffusion_test(dem_analysis_test verification SOURCES dem_analysis_test.cpp LIBRARIES suffusion::dem)
suffusion_test(erosion_measures_test unit SOURCES erosion_measures_test.cpp LIBRARIES suffusion::dem)
suffusion_test(cfd_seepage_test verification SOURCES cfd_seepage_test.cpp LIBRARIES suffusion::dem)
suffusion_test(cfd_navier_stokes_test verification SOURCES cfd_navier_stokes_test.cpp LIBRARIES suffusion::dem)
suffusion_test(dem_preparation_test verification SOURCES dem_preparation_test.cpp LIBRARIES suffusion::dem)
suffusion_test(dem_restart_test verification SOURCES dem_restart_test.cpp
               LIBRARIES suffusion::dem suffusion::common)
target_compile_definitions(dem_restart_test PRIVATE SUFFUSION_VTP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/read_vtp.py")
suffusion_test(dem_threads_test verification SOURCES dem_threads_test.cpp LIBRARIES suffusion::dem
               PROPERTIES RUN_SERIAL TRUE ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

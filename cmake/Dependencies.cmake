# Every external library, found once, used through imported targets.
# scripts/install-deps.sh installs the Debian 12 packages that provide them.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)           # Eigen3::Eigen
if(SUFFUSION_PREDICTOR_ONLY)
  message(STATUS "suffusion: the predictor alone, Eigen ${Eigen3_VERSION}")
  return()
endif()
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode kinsol ida nvecserial
             sunlinsoldense sunmatrixdense)           # SUNDIALS::cvode_shared, ...
find_package(NLopt 2.7 REQUIRED)                      # NLopt::nlopt
find_package(GSL 2.7 REQUIRED)                        # GSL::gsl
find_package(tomlplusplus 3 REQUIRED)                 # tomlplusplus::tomlplusplus
find_package(CLI11 2 REQUIRED)                        # CLI11::CLI11

# Debian installs serial and MPI builds of HDF5 side by side; the run files use the serial one.
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)         # hdf5::hdf5
find_package(ZLIB REQUIRED)                           # ZLIB::ZLIB (run-file checksums)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Found a parallel HDF5 (${HDF5_INCLUDE_DIRS}); suffusion needs the serial "
                      "build (Debian: libhdf5-dev, /usr/lib/<arch>/hdf5/serial).")
endif()

# MPI is optional: with it, `mpirun -np N suffusion train sweep` spreads a sweep's cases over
# ranks. Debian's libopenmpi-dev comes with libsundials-dev.
if(SUFFUSION_WITH_MPI)
  find_package(MPI COMPONENTS C)                      # MPI::MPI_C
  if(NOT MPI_C_FOUND)
    message(STATUS "suffusion: no MPI found; train sweep runs as a process pool only")
  endif()
endif()

if(SUFFUSION_BUILD_TESTS)
  find_package(GTest REQUIRED)                        # GTest::gtest_main
  find_package(benchmark REQUIRED)                    # benchmark::benchmark
endif()

message(STATUS "suffusion: Eigen ${Eigen3_VERSION}, SUNDIALS ${SUNDIALS_VERSION}, "
               "NLopt ${NLopt_VERSION}, GSL ${GSL_VERSION}, HDF5 ${HDF5_VERSION}, "
               "toml++ ${tomlplusplus_VERSION}, CLI11 ${CLI11_VERSION}")

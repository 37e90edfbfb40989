# common: infrastructure only, no physics: the config engine (TOML) with its schema registry, run
# files (HDF5), checkpoints, progress reporting, atomic files, CSV. Each solver declares its own
# scene schemas.
add_library(suffusion_common
  src/atomic_file.cpp
  src/checkpoint.cpp
  src/config.cpp
  src/config_docs.cpp
  src/config_schema.cpp
  src/toml_limits.cpp
  src/format.cpp
  src/h5_util.cpp
  src/progress.cpp
  src/run_file.cpp
  src/run_file_seal.cpp
  src/series_csv.cpp
  src/table_csv.cpp
)
add_library(suffusion::common ALIAS suffusion_common)
add_dependencies(suffusion_common suffusion_git_describe)
target_include_directories(suffusion_common
  PUBLIC include ${SUFFUSION_GENERATED_DIR}
  PRIVATE src)
target_link_libraries(suffusion_common PRIVATE tomlplusplus::tomlplusplus hdf5::hdf5 ZLIB::ZLIB)
suffusion_warnings(suffusion_common)

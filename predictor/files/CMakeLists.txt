# The predictor's files: the `element` scene and `element_params` parameter file schemas, and
# the scene keys of the predictor's parameter tables. Outside the embeddable core (they read
# TOML through common/); the CLI, the fits and the FEM scenes' critical-state sets use them.
add_library(suffusion_element_files
  src/element_params_file.cpp
  src/element_scene.cpp
  src/parameter_keys.cpp
)
add_library(suffusion::element_files ALIAS suffusion_element_files)
target_include_directories(suffusion_element_files PUBLIC include)
target_link_libraries(suffusion_element_files PUBLIC suffusion::predictor suffusion::common)
suffusion_warnings(suffusion_element_files)

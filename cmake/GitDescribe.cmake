# Generates <build>/generated/suffusion/git_describe.hpp on every build, rewriting it only when
# `git describe` changes, so run files and --version name the exact source they came from.
set(SUFFUSION_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
add_custom_target(suffusion_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${SUFFUSION_GENERATED_DIR}/suffusion/git_describe.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteGitDescribe.cmake
  BYPRODUCTS ${SUFFUSION_GENERATED_DIR}/suffusion/git_describe.hpp
  COMMENT "git describe")

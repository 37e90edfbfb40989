# The dependency direction of DESIGN (docs/architecture.md), enforced at configure time on the
# targets' link interfaces: a target that links a library outside its allowed set stops the
# configure with a message naming both. The include rules are checked by
# tests/architecture/include_rules.sh.

# suffusion_allow_links(TARGET ALLOWED...): every library TARGET links (its own and its
# interface links) must be one of ALLOWED; generator expressions ($<...>) and plain linker
# flags are skipped.
function(suffusion_allow_links target)
  get_target_property(own ${target} LINK_LIBRARIES)
  get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
  foreach(library IN LISTS own interface)
    if(NOT library OR library MATCHES "^\\$<" OR library MATCHES "^-")
      continue()
    endif()
    if(NOT library IN_LIST ARGN)
      message(FATAL_ERROR "dependency rule: ${target} links ${library}; it may link only: ${ARGN}")
    endif()
  endforeach()
endfunction()

# Called at the end of the top CMakeLists.txt, once every target exists.
function(suffusion_check_dependency_rules)
  # The predictor embeds: nothing of ours but the units and sign conventions.
  suffusion_allow_links(suffusion_predictor suffusion::conventions Eigen3::Eigen)
  if(TARGET suffusion_common)
    # Infrastructure: no physics (not even the units), no solver, no training.
    suffusion_allow_links(suffusion_common tomlplusplus::tomlplusplus hdf5::hdf5 ZLIB::ZLIB)
    # The reference solvers never link each other, nor the training pipeline.
    get_target_property(dem_links suffusion_dem LINK_LIBRARIES)
    get_target_property(fem_links suffusion_fem LINK_LIBRARIES)
    foreach(forbidden suffusion::fem suffusion_fem suffusion::training suffusion_training)
      if(forbidden IN_LIST dem_links)
        message(FATAL_ERROR "dependency rule: suffusion_dem links ${forbidden}")
      endif()
    endforeach()
    foreach(forbidden suffusion::dem suffusion_dem suffusion::training suffusion_training)
      if(forbidden IN_LIST fem_links)
        message(FATAL_ERROR "dependency rule: suffusion_fem links ${forbidden}")
      endif()
    endforeach()
  endif()
endfunction()

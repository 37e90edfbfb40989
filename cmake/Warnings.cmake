# suffusion_warnings(TARGET): the project's warning set, as errors when SUFFUSION_WERROR is on.
function(suffusion_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(SUFFUSION_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

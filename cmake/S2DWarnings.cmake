# Warnings are set per target, so third-party headers (included as SYSTEM) stay quiet.
function(s2d_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                            -Wno-sign-conversion -Wnon-virtual-dtor
                                            -Wno-missing-field-initializers)
  if(S2D_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

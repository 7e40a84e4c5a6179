# hrlnav_torch_pch(TARGET...): compile the targets with LibTorch's headers precompiled.
# torch/torch.h costs ~20 s of a ~35 s compile; parsed once per build, a clean build
# (CI builds three) takes minutes less. A precompiled header is valid only for the
# flags it was made with and GCC's -fPIC and -fPIE differ, so libraries share one
# (made with the first library named) and executables another.
option(HRLNAV_TORCH_PCH "precompile LibTorch's headers for the targets that use them" ON)

function(hrlnav_torch_pch)
  if(NOT HRLNAV_TORCH_PCH)
    return()
  endif()
  foreach(target IN LISTS ARGN)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      set(kind exe)
    else()
      set(kind lib)
    endif()
    get_property(owner GLOBAL PROPERTY HRLNAV_TORCH_PCH_${kind})
    if(owner)
      target_precompile_headers(${target} REUSE_FROM ${owner})
    else()
      target_precompile_headers(${target} PRIVATE <torch/torch.h>)
      set_property(GLOBAL PROPERTY HRLNAV_TORCH_PCH_${kind} ${target})
    endif()
  endforeach()
endfunction()

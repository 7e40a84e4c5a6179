# The learning core: LibTorch networks, SAC, replay with goal relabelling,
# checkpoints. Knows nothing of navigation.
hrlnav_library(learn SOURCES runtime.cpp tanh_gaussian.cpp networks.cpp replay_buffer.cpp transition_log.cpp archive_io.cpp adam.cpp sac.cpp ppo.cpp policy.cpp
  DEPS hrlnav::core ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
# Debian's LibTorch links whatever libblas.so.3 the system selected; the reference
# BLAS is ~100x slower and OpenBLAS's pthread build fights torch's OpenMP pool.
# Prefer the OpenMP OpenBLAS when it is installed, without system-wide changes:
# an RPATH (not RUNPATH) also applies to libtorch's own dependencies.
set(HRLNAV_OPENBLAS_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-openmp" CACHE PATH "OpenMP OpenBLAS directory")
if(EXISTS "${HRLNAV_OPENBLAS_DIR}/libblas.so.3")
  target_link_options(hrlnav_learn INTERFACE "LINKER:--disable-new-dtags" "LINKER:-rpath,${HRLNAV_OPENBLAS_DIR}")
else()
  message(WARNING "hrlnav: ${HRLNAV_OPENBLAS_DIR} not found; SAC updates may be slow (apt install libopenblas0-openmp)")
endif()
hrlnav_torch_pch(hrlnav_learn)

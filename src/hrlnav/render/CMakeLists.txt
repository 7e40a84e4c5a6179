hrlnav_library(render SOURCES scene.cpp png_renderer.cpp
  DEPS hrlnav::sim hrlnav::map hrlnav::geometry hrlnav::core
  PRIVATE_DEPS PkgConfig::CAIRO)

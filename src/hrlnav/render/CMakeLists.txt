pkg_check_modules(CGIF REQUIRED IMPORTED_TARGET cgif)
hrlnav_library(render SOURCES scene.cpp scene_renderer.cpp image.cpp gif_writer.cpp value_panel.cpp
  DEPS hrlnav::sim hrlnav::map hrlnav::geometry hrlnav::core
  PRIVATE_DEPS PkgConfig::CAIRO PkgConfig::CGIF fmt::fmt)

hrlnav_library(report SOURCES charts.cpp notable_moments.cpp episode_explanation.cpp report.cpp
  DEPS hrlnav::render hrlnav::scenario hrlnav::eval hrlnav::geometry PkgConfig::CAIRO
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

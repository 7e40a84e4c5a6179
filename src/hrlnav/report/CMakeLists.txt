hrlnav_library(report SOURCES charts.cpp report.cpp
  DEPS hrlnav::render hrlnav::scenario hrlnav::geometry PkgConfig::CAIRO
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

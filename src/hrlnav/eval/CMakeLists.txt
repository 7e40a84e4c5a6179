hrlnav_library(eval SOURCES episode.cpp evaluation.cpp record_codec.cpp
  DEPS hrlnav::agents hrlnav::scenario hrlnav::sim hrlnav::map hrlnav::planning
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

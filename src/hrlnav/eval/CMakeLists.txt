hrlnav_library(eval SOURCES episode.cpp DEPS hrlnav::agents hrlnav::sim hrlnav::map)

hrlnav_library(crowd SOURCES orca.cpp crowd_model.cpp pedestrians.cpp
  DEPS hrlnav::sim hrlnav::map hrlnav::geometry hrlnav::core)

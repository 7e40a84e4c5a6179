hrlnav_library(planning SOURCES route_guide.cpp DEPS hrlnav::map)

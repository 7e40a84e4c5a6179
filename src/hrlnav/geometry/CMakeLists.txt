hrlnav_library(geometry SOURCES shapes.cpp DEPS hrlnav::core)

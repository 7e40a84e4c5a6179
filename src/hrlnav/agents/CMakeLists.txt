hrlnav_library(agents SOURCES agent.cpp DEPS hrlnav::sim)

hrlnav_library(agents SOURCES agent.cpp dwa.cpp DEPS hrlnav::sim)

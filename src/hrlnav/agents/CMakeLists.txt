hrlnav_library(agents SOURCES agent.cpp dwa.cpp footprint_rollout.cpp safety_shield.cpp DEPS hrlnav::sim)

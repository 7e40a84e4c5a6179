hrlnav_library(agents SOURCES agent.cpp deployment_layers.cpp dwa.cpp footprint_rollout.cpp rotation_shim.cpp safety_shield.cpp DEPS hrlnav::sim)

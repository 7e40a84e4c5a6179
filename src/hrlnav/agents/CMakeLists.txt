hrlnav_library(agents SOURCES agent.cpp back_up_recovery.cpp deployment_layers.cpp dwa.cpp footprint_rollout.cpp rotation_shim.cpp safety_shield.cpp DEPS hrlnav::sim)

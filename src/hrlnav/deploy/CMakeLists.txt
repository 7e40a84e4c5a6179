# Deployment profiles: which layers (route guide, rotation shim, safety shield,
# back-up recovery) an agent runs behind, read from one YAML schema for the CLI and ROS,
# and the agent deployed behind them.
hrlnav_library(deploy SOURCES deployment_profile.cpp DEPS hrlnav::agents hrlnav::planning PRIVATE_DEPS hrlnav::scenario hrlnav::hierarchy)
hrlnav_torch_pch(hrlnav_deploy)

# The ROS-free half of the ROS integration (C++17-clean headers, C++20 inside):
# built and tested whether or not ROS is installed.
hrlnav_library(ros_bridge SOURCES controller_core.cpp sim_core.cpp explain.cpp DEPS hrlnav::agents hrlnav::scenario hrlnav::sim PRIVATE_DEPS hrlnav::deploy hrlnav::hierarchy hrlnav::baselines hrlnav::planning)

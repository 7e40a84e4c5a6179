#pragma once
// Reading robot data from a rosbag (the rosbag C++ API). C++17, no ROS types.
#include <string>

#include "hrlnav/ros_bridge/explain.hpp"

namespace hrlnav::ros_bridge {

/// Scans, odometry and the last goal (PoseStamped, taken as odometry-frame
/// coordinates) on the given topics. Throws std::runtime_error naming the file.
Recording read_bag(const std::string& path, const std::string& scan_topic, const std::string& odom_topic,
                   const std::string& goal_topic);

}  // namespace hrlnav::ros_bridge

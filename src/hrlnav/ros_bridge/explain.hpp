#pragma once
// Replaying recorded robot data through an agent (the paper ran its high-level
// policy on LiDAR recorded in a shopping mall): what the agent would have commanded
// and how it explains itself, step by step. C++17 header: see controller_core.hpp.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hrlnav/ros_bridge/controller_core.hpp"

namespace hrlnav::ros_bridge {

struct Recording {
  std::vector<LaserScanData> scans;               ///< in time order
  std::vector<OdomData> odometry;                 ///< in time order
  std::optional<std::pair<double, double>> goal;  ///< odometry frame, if recorded
};

struct ExplanationTrace {
  std::vector<std::string> names;  ///< explanation value names (empty if the agent has none)
  std::vector<double> time_s;      ///< since the first scan
  std::vector<double> v;
  std::vector<double> w;
  std::vector<std::string> reason;
  std::vector<std::vector<double>> values;
};

/// Runs `agent` on every scan with the latest odometry before it, towards `goal`
/// (or the recording's goal). Throws std::invalid_argument if there is no goal,
/// no scan or no odometry.
ExplanationTrace explain_recording(const Recording& recording, const std::string& agent,
                                   std::optional<std::pair<double, double>> goal);

}  // namespace hrlnav::ros_bridge

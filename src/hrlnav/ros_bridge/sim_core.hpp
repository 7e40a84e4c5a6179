#pragma once
// The simulator as a ROS node needs it, without ROS: a scenario's episode stepped
// by velocity commands, and what a robot would publish (scan, odometry, map,
// pedestrians, footprint). C++17 header: see controller_core.hpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hrlnav/ros_bridge/map_data.hpp"

namespace hrlnav::ros_bridge {

struct SimSettings {
  std::string scenario = "mall";  ///< built-in name or scenario YAML
  std::uint64_t seed = 0;
  bool end_on_crash = false;  ///< on a robot, a bump does not end the world
  /// m/s the simulated base may back up (a controller's back-up recovery sends
  /// negative speeds); 0: the paper's robot, which never reverses.
  double reverse_max = 0.0;
};

struct Disc {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

class SimCore {
 public:
  /// Throws hrlnav::InputError for a bad scenario.
  explicit SimCore(const SimSettings& settings);
  ~SimCore();
  SimCore(const SimCore&) = delete;
  SimCore& operator=(const SimCore&) = delete;

  /// Advances one control period with the command (clipped; NaN/inf count as zero).
  void step(double v, double w);
  void reset();

  double dt() const;
  double time() const;  ///< s since the episode began
  /// Robot pose and velocity (x, y, yaw; v, w).
  void pose(double& x, double& y, double& yaw) const;
  void velocity(double& v, double& w) const;
  void goal(double& x, double& y) const;
  /// "running", "success", "collision" (with end_on_crash) or "timeout".
  std::string status() const;
  int crashes() const;

  const std::vector<float>& scan() const;
  float scan_angle_min() const;
  float scan_angle_increment() const;
  float scan_range_max() const;

  MapData map() const;
  std::vector<Disc> pedestrians() const;
  /// Footprint corners in the base frame (counter-clockwise): "body", "collision"
  /// (scan inside is a crash) or "discomfort".
  std::vector<std::pair<double, double>> footprint(const std::string& which = "body") const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hrlnav::ros_bridge

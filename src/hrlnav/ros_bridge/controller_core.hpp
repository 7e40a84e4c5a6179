#pragma once
// The robot-side controller without ROS: turns laser scans, odometry and a goal
// into safe velocity commands with an agent, and decides when to stop. The ROS
// node (ros/controller_node.cpp) only converts messages.
//
// This header is C++17 on purpose: ROS 1 message headers do not compile as C++20,
// so ROS code includes only these bridge headers.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hrlnav/ros_bridge/map_data.hpp"

namespace hrlnav::ros_bridge {

/// A sensor_msgs/LaserScan, in the robot's base frame.
struct LaserScanData {
  double stamp = 0.0;  ///< s
  float angle_min = 0.0F;
  float angle_increment = 0.0F;
  float range_min = 0.0F;
  float range_max = 0.0F;
  std::vector<float> ranges;
};

/// A nav_msgs/Odometry reduced to the plane.
struct OdomData {
  double stamp = 0.0;
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double v = 0.0;
  double w = 0.0;
};

struct ControllerSettings {
  std::string agent = "dwa";
  double timeout_s = 0.5;       ///< scan or odometry older than this: stop
  double goal_tolerance = 0.5;  ///< m: stop when this close to the goal
  /// The deployment profile, as `hrlnav eval --deploy`/`--set`: "none" (the agent
  /// alone), "full" or a profile YAML (docs/DEPLOYMENT.md), then LAYER.KEY=VALUE
  /// changes. With a route layer the controller plans on the static map (set_map)
  /// and gives the agent a waypoint along the route instead of the goal; that needs
  /// the map and the map -> odom transform. With a back-up recovery cmd_vel may
  /// carry negative speeds.
  std::string deploy = "none";
  std::vector<std::string> deploy_settings;
  /// Map cells at or above this occupancy (%) are walls for the route, as are
  /// unknown ones (map_server's default occupied_thresh, 0.65).
  int occupied_threshold = 65;
};

struct ControlOutput {
  double v = 0.0;
  double w = 0.0;
  bool driving = false;  ///< false: a stop (see `reason`)
  /// "driving", "no goal", "no scan", "no odometry", "stale scan", "stale odometry",
  /// "goal reached", "agent error: ...", and with the route guide "no map",
  /// "no map pose" (no map -> odom transform), "no route to goal".
  std::string reason;
  bool shield_intervened = false;  ///< with the shield: it changed the agent's command
  bool shim_turning = false;       ///< with the rotation shim: it turned the robot in place
  bool backing_up = false;         ///< with the back-up recovery: it backed the robot up
  std::vector<std::string> explanation_names;
  std::vector<double> explanation;
  /// With the route guide: where the agent is heading (map frame), and the whole
  /// route (map frame, robot to goal) in the update that planned a new one.
  bool has_waypoint = false;
  double waypoint_x = 0.0;
  double waypoint_y = 0.0;
  bool route_changed = false;
  std::vector<std::pair<double, double>> route;
};

/// Resamples any scan to `rays` rays over 360 degrees, ray 0 at -pi (the policy's
/// sensor): each target ray takes the nearest source ray within half a source
/// increment; NaN, inf, out-of-range returns and directions the scan does not cover
/// become "no return" (max_range).
std::vector<float> resample_scan(const LaserScanData& scan, int rays, double max_range);

class ControllerCore {
 public:
  /// Throws std::invalid_argument for an unknown agent spec or bad settings, and
  /// hrlnav::InputError (a std::runtime_error) naming the field for a bad profile.
  explicit ControllerCore(const ControllerSettings& settings);
  ~ControllerCore();
  ControllerCore(const ControllerCore&) = delete;
  ControllerCore& operator=(const ControllerCore&) = delete;

  void on_scan(const LaserScanData& scan);
  void on_odom(const OdomData& odom);
  /// Goal in the odometry frame.
  void set_goal(double x, double y);
  /// Goal in the map frame (with the route guide: a goal that stays put on the map
  /// while localisation corrects the odometry).
  void set_map_goal(double x, double y);
  /// The static map for the route guide (ignored without it); the route is planned
  /// anew. Throws std::invalid_argument naming the field for a malformed grid.
  void set_map(const MapData& map);
  /// The map -> odom transform: where the odometry frame's origin lies on the map.
  void set_map_to_odom(double x, double y, double yaw);
  void clear_map_to_odom();
  /// The command for time `now` (same clock as the stamps). Never NaN; always
  /// within the robot's limits; zero whenever it is not safe to drive.
  ControlOutput update(double now);
  const ControllerSettings& settings() const noexcept;
  /// Whether the deployment profile has a route guide (then goals are held in the map frame).
  bool route_guide() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hrlnav::ros_bridge

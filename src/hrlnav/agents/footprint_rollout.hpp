#pragma once
// The collision check that local planners share: the scan as points in the robot
// frame, and how close a footprint comes to them while the robot drives a constant
// command for a while (its own kinematics, the world held still). DWA scores
// rollouts with it; the safety shield vetoes commands with it.
#include <cstddef>
#include <vector>

#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/sensor/lidar.hpp"
#include "hrlnav/sim/robot.hpp"

namespace hrlnav {

class FootprintRollout {
 public:
  /// The rays' directions come from `lidar` (mounted at the base origin).
  FootprintRollout(const RobotConfig& robot, const LidarConfig& lidar);

  /// Keeps the scan's points nearer than `range` metres, in the robot frame.
  void set_scan(const std::vector<float>& scan, double range);
  const std::vector<Vec2>& points() const noexcept { return points_; }
  /// Unit vector of ray `i` in the robot frame (i < rays()).
  Vec2 ray_direction(std::size_t i) const noexcept { return {cos_[i], sin_[i]}; }
  std::size_t rays() const noexcept { return cos_.size(); }

  /// Smallest distance from `footprint` (base frame) to the points, over the poses
  /// reached after each `step` seconds of driving `cmd` for `duration` seconds
  /// (at least one pose); -1 as soon as a point lies inside it. `end` (if given)
  /// gets the last pose, or the first one that collides. +infinity with no points.
  double clearance(Twist cmd, double duration, double step, const Rect& footprint, Pose2* end = nullptr) const;
  /// The same at the current pose (the robot frame's origin).
  double clearance_here(const Rect& footprint) const;
  /// The clearance a command must keep to be safe here: `margin`, or, where the robot
  /// is already closer than that (a narrow door), no less than now; 0 if the scan is
  /// inside the footprint already.
  double required_clearance(const Rect& footprint, double margin) const;
  /// Whether driving `cmd` for `duration` (poses every `step`) keeps `required` from the points.
  bool keeps_clear(Twist cmd, double duration, double step, const Rect& footprint, double required) const;

 private:
  /// Distance from `footprint` at `pose` to the nearest point; -1 if one is inside.
  double clearance_at(const Pose2& pose, const Rect& footprint) const;

  RobotConfig robot_;
  std::vector<double> cos_;
  std::vector<double> sin_;
  std::vector<Vec2> points_;
};

/// `r` grown by `margin` on every side.
inline Rect grown(Rect r, double margin) noexcept {
  r.x_min -= margin;
  r.x_max += margin;
  r.y_min -= margin;
  r.y_max += margin;
  return r;
}

}  // namespace hrlnav

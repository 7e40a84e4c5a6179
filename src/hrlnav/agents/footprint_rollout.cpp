#include "hrlnav/agents/footprint_rollout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrlnav {

FootprintRollout::FootprintRollout(const RobotConfig& robot, const LidarConfig& lidar) : robot_(robot) {
  const Lidar l(lidar);
  cos_.reserve(static_cast<std::size_t>(l.rays()));
  sin_.reserve(static_cast<std::size_t>(l.rays()));
  for (int i = 0; i < l.rays(); ++i) {
    cos_.push_back(std::cos(l.angle(i)));
    sin_.push_back(std::sin(l.angle(i)));
  }
}

void FootprintRollout::set_scan(const std::vector<float>& scan, double range) {
  points_.clear();
  for (std::size_t i = 0; i < scan.size() && i < cos_.size(); ++i) {
    const double r = scan[i];
    if (r < range) points_.push_back({r * cos_[i], r * sin_[i]});
  }
}

double FootprintRollout::clearance_at(const Pose2& pose, const Rect& footprint) const {
  // The hot loop of DWA: one rotation per pose, not per point.
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  double clearance_sq = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points_) {
    const double dx = p.x - pose.x;
    const double dy = p.y - pose.y;
    const Vec2 local{c * dx + s * dy, -s * dx + c * dy};
    const double d2 = squared_distance_to_rect(local, footprint);
    if (d2 == 0.0 && footprint.contains(local)) return -1.0;
    clearance_sq = std::min(clearance_sq, d2);
  }
  return std::sqrt(clearance_sq);
}

double FootprintRollout::clearance_here(const Rect& footprint) const { return clearance_at({}, footprint); }

double FootprintRollout::required_clearance(const Rect& footprint, double margin) const {
  const double here = clearance_here(footprint);
  return here < 0.0 ? 0.0 : std::min(margin, here - 1e-3);
}

bool FootprintRollout::keeps_clear(Twist cmd, double duration, double step, const Rect& footprint,
                                   double required) const {
  const double c = clearance(cmd, duration, step, footprint);
  return c >= 0.0 && c >= required;
}

double FootprintRollout::clearance(Twist cmd, double duration, double step, const Rect& footprint, Pose2* end) const {
  RobotConfig kinematics = robot_;
  kinematics.dt = step;
  Pose2 pose;  // robot frame: start at the origin
  double clearance = std::numeric_limits<double>::infinity();
  const int steps = std::max(1, static_cast<int>(std::lround(duration / step)));
  for (int k = 0; k < steps; ++k) {
    pose = integrate(pose, cmd, kinematics);
    const double c = clearance_at(pose, footprint);
    if (c < 0.0) {
      if (end) *end = pose;
      return -1.0;
    }
    clearance = std::min(clearance, c);
  }
  if (end) *end = pose;
  return clearance;
}

}  // namespace hrlnav

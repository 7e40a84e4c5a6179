#include "hrlnav/sim/robot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hrlnav {

ClippedTwist clip_twist(const Twist& cmd, const RobotConfig& config) {
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) {
    throw std::invalid_argument("velocity command is not finite: v=" + std::to_string(cmd.v) +
                                " w=" + std::to_string(cmd.w));
  }
  ClippedTwist out;
  out.twist.v = std::clamp(cmd.v, std::min(lowest_speed(config), config.v_max), config.v_max);
  out.twist.w = std::clamp(cmd.w, -config.w_max, config.w_max);
  out.clipped = out.twist != cmd;
  return out;
}

Pose2 integrate(const Pose2& pose, const Twist& cmd, const RobotConfig& config) noexcept {
  const double d = config.rotation_center_offset;
  const double cx = pose.x + d * std::cos(pose.theta);
  const double cy = pose.y + d * std::sin(pose.theta);
  const double theta = wrap_angle(pose.theta + cmd.w * config.dt);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const double nx = cx + cmd.v * config.dt * c;
  const double ny = cy + cmd.v * config.dt * s;
  return {nx - d * c, ny - d * s, theta};
}

}  // namespace hrlnav

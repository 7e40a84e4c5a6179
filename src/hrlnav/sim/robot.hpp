#pragma once
// The differential-drive robot of the paper's reference ("KETI"): velocity limits,
// kinematics about an offset centre of rotation, and its three footprints.
#include <cstdint>

#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/geometry/shapes.hpp"

namespace hrlnav {

/// A velocity command: linear v (m/s) and angular w (rad/s).
struct Twist {
  double v = 0.0;
  double w = 0.0;
  constexpr bool operator==(const Twist&) const noexcept = default;
};

struct RobotConfig {
  double v_min = 0.0;
  double v_max = 0.5;
  double w_max = 0.64;  ///< |w| limit
  /// How fast the base may back up (m/s). 0, the paper's robot: the policies' action
  /// space starts at v_min = 0 and they never ask for it; a recovery layer may
  /// (BackUpRecoveryAgent), where the deployment allows it.
  double reverse_max = 0.0;
  double dt = 0.2;  ///< control period (s)
  /// The centre of rotation lies this far ahead of the base origin along the heading.
  double rotation_center_offset = 0.14474;
  Rect body{-0.70, 0.30, -0.40, 0.40};        ///< the physical footprint (base frame)
  Rect collision{-0.70, 0.60, -0.60, 0.60};   ///< scan inside this is a crash
  Rect discomfort{-0.70, 1.10, -1.10, 1.10};  ///< scan inside this is discomfort
};

/// Result of clipping a command to the robot's limits.
struct ClippedTwist {
  Twist twist;
  bool clipped = false;  ///< true if either component was outside its range
};

/// The lowest linear speed the base accepts: v_min, or -reverse_max where it may back up.
inline double lowest_speed(const RobotConfig& config) noexcept {
  return config.v_min < -config.reverse_max ? config.v_min : -config.reverse_max;
}

/// Clips to [lowest_speed, v_max] x [-w_max, w_max]. Throws std::invalid_argument on NaN or
/// infinite components: such a command is a bug upstream, never something to drive.
ClippedTwist clip_twist(const Twist& cmd, const RobotConfig& config);

/// One control period of motion: move to the centre of rotation, rotate by w*dt,
/// advance v*dt along the new heading, move back. The heading is wrapped.
Pose2 integrate(const Pose2& pose, const Twist& cmd, const RobotConfig& config) noexcept;

}  // namespace hrlnav

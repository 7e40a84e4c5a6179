#pragma once
// How a navigation observation becomes network input, with the reference's
// normalisation (PAPER.md §4): scan clipped to 6 m, scan/6 - 0.5; goal
// distance/20 - 0.5; heading as is (rad); v and w min-max scaled to [-0.5, 0.5];
// each skill weight scaled from [0, 0.2] to [-0.5, 0.5]. Our deviation: the goal
// distance is clipped (at 20 m), so that a goal 57 m away across a real map reads
// as the farthest a network was trained on, not as an input it never saw.
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "hrlnav/sim/nav_env.hpp"
#include "hrlnav/sim/robot.hpp"
#include "hrlnav/skills/skill_vector.hpp"

namespace hrlnav {

struct ObservationEncoding {
  double scan_clip = 6.0;             ///< m
  double goal_distance_scale = 20.0;  ///< m
  /// m; farther goals are encoded as this far. 0: no clip (the reference's, and
  /// that of policies trained before the clip; their files do not record one).
  double goal_distance_clip = 20.0;
  /// The largest goal distance the encoding distinguishes (m): the clip, or
  /// infinity where there is none.
  double goal_distance_limit() const noexcept {
    return goal_distance_clip > 0.0 ? goal_distance_clip : std::numeric_limits<double>::infinity();
  }
  RobotConfig robot;  ///< velocity ranges for min-max scaling

  /// 4 goal/velocity features, plus 5 when a skill is given.
  static constexpr int kBaseFeatures = 4;

  void encode_scan(const Observation& obs, std::span<float> out) const;
  /// Goal distance and heading from the robot's position/heading to `goal`
  /// (for relabelling), in the encoded form.
  void encode_goal(double distance, double angle, std::span<float> out) const;
  /// [goal distance, heading, v, w] (+ skill) into `out`.
  void encode_features(const Observation& obs, const std::optional<SkillVector>& skill, std::span<float> out) const;

  /// The network's action in [-1, 1]^2 mapped linearly onto [v_min, v_max] x [-w_max, w_max].
  Twist action_to_twist(float a_linear, float a_angular) const;
  /// The inverse of action_to_twist (for recording given commands).
  std::array<float, 2> twist_to_action(const Twist& twist) const;
};

}  // namespace hrlnav

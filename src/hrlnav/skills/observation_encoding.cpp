#include "hrlnav/skills/observation_encoding.hpp"

#include <algorithm>

namespace hrlnav {

namespace {

/// [lo, hi] -> [-0.5, 0.5]; outside it (a robot backing up below v_min), the nearest end.
float min_max(double x, double lo, double hi) {
  return static_cast<float>(std::clamp((x - lo) / (hi - lo), 0.0, 1.0) - 0.5);
}

}  // namespace

void ObservationEncoding::encode_scan(const Observation& obs, std::span<float> out) const {
  const auto clip = static_cast<float>(scan_clip);
  const auto inv = static_cast<float>(1.0 / scan_clip);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::min(obs.scan[i], clip) * inv - 0.5F;
}

void ObservationEncoding::encode_goal(double distance, double angle, std::span<float> out) const {
  out[0] = static_cast<float>(std::min(distance, goal_distance_limit()) / goal_distance_scale - 0.5);
  out[1] = static_cast<float>(angle);
}

void ObservationEncoding::encode_features(const Observation& obs, const std::optional<SkillVector>& skill,
                                          std::span<float> out) const {
  encode_goal(obs.goal_distance, obs.goal_angle, out);
  out[2] = min_max(obs.velocity.v, robot.v_min, robot.v_max);
  out[3] = min_max(obs.velocity.w, -robot.w_max, robot.w_max);
  if (skill) {
    for (std::size_t i = 0; i < skill->size(); ++i) out[kBaseFeatures + i] = min_max((*skill)[i], 0.0, kSkillWeightMax);
  }
}

Twist ObservationEncoding::action_to_twist(float a_linear, float a_angular) const {
  const double l = std::clamp(static_cast<double>(a_linear), -1.0, 1.0);
  const double w = std::clamp(static_cast<double>(a_angular), -1.0, 1.0);
  return {robot.v_min + (l + 1.0) * 0.5 * (robot.v_max - robot.v_min), w * robot.w_max};
}

std::array<float, 2> ObservationEncoding::twist_to_action(const Twist& t) const {
  return {static_cast<float>(2.0 * (t.v - robot.v_min) / (robot.v_max - robot.v_min) - 1.0),
          static_cast<float>(t.w / robot.w_max)};
}

}  // namespace hrlnav

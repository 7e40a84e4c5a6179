#include "hrlnav/skills/skill_agent.hpp"

#include <torch/torch.h>

#include <cmath>

#include "hrlnav/core/error.hpp"

namespace hrlnav {

nlohmann::json skill_policy_info(const ObservationEncoding& e) {
  return {{"kind", "skill-family"},
          {"skill_names", kSkillNames},
          {"scan_clip", e.scan_clip},
          {"goal_distance_scale", e.goal_distance_scale},
          {"goal_distance_clip", e.goal_distance_clip},
          {"v_min", e.robot.v_min},
          {"v_max", e.robot.v_max},
          {"w_max", e.robot.w_max}};
}

ObservationEncoding skill_encoding_of(const learn::Policy& policy, int rays) {
  const nlohmann::json& info = policy.info();
  const std::string& source = policy.source();
  if (info.value("kind", "") != "skill-family") throw InputError(source, "info.kind", "not a phase-1 skill family");
  if (policy.observation().feature_dim != ObservationEncoding::kBaseFeatures + 5 || policy.action_dim() != 2) {
    throw InputError(source, "header", "expects 9 features and 2 actions");
  }
  if (policy.observation().signal_length != rays) {
    throw InputError(source, "signal_length", "the network takes " + std::to_string(policy.observation().signal_length) +
                                                  " rays, this LiDAR has " + std::to_string(rays));
  }
  return encoding_from_policy_info(info, source);
}

ObservationEncoding encoding_from_policy_info(const nlohmann::json& info, const std::string& source) {
  ObservationEncoding e;
  const auto number = [&](const char* key) {
    if (!info.contains(key) || !info.at(key).is_number()) throw InputError(source, std::string("info.") + key, "missing");
    return info.at(key).get<double>();
  };
  e.scan_clip = number("scan_clip");
  e.goal_distance_scale = number("goal_distance_scale");
  // Files from before the clip have none: they keep reading distances unclipped.
  e.goal_distance_clip = info.contains("goal_distance_clip") ? number("goal_distance_clip") : 0.0;
  if (!(e.goal_distance_scale > 0.0) || !std::isfinite(e.goal_distance_scale)) {
    throw InputError(source, "info.goal_distance_scale", "must be a positive number");
  }
  if (!(e.goal_distance_clip >= 0.0) || !std::isfinite(e.goal_distance_clip)) {
    throw InputError(source, "info.goal_distance_clip", "must be a number >= 0 (0: no clip)");
  }
  e.robot.v_min = number("v_min");
  e.robot.v_max = number("v_max");
  e.robot.w_max = number("w_max");
  return e;
}

SkillAgent::SkillAgent(std::shared_ptr<const learn::Policy> policy, SkillVector skill, std::string spec, int rays)
    : policy_(std::move(policy)), encoding_(skill_encoding_of(*policy_, rays)), skill_(skill), spec_(std::move(spec)) {}

Twist SkillAgent::act(const Observation& obs) {
  const auto rays = static_cast<std::int64_t>(obs.scan.size());
  torch::Tensor signal = torch::empty({1, rays});
  torch::Tensor features = torch::empty({1, ObservationEncoding::kBaseFeatures + 5});
  encoding_.encode_scan(obs, {signal.data_ptr<float>(), static_cast<std::size_t>(rays)});
  encoding_.encode_features(obs, skill_, {features.data_ptr<float>(), 9});
  const torch::Tensor a = policy_->act(signal, features);
  return encoding_.action_to_twist(a[0][0].item<float>(), a[0][1].item<float>());
}

std::optional<Explanation> SkillAgent::explanation() const {
  return Explanation{{kSkillNames.begin(), kSkillNames.end()}, {skill_.begin(), skill_.end()}};
}

}  // namespace hrlnav

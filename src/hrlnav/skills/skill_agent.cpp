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
    throw InputError(source, "signal_length",
                     "the network takes " + std::to_string(policy.observation().signal_length) +
                         " rays, this LiDAR has " + std::to_string(rays));
  }
  return encoding_from_policy_info(info, source);
}

ObservationEncoding encoding_from_policy_info(const nlohmann::json& info, const std::string& source) {
  ObservationEncoding e;
  // Bounds wide enough for any wheeled robot and LiDAR, narrow enough to refuse garbage.
  const auto number = [&](const char* key, double lo, double hi, const char* rule) {
    const std::string field = std::string("info.") + key;
    if (!info.contains(key) || !info.at(key).is_number()) throw InputError(source, field, "missing");
    const double v = info.at(key).get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      throw InputError(source, field, "is " + info.at(key).dump() + ", " + rule);
    return v;
  };
  e.scan_clip = number("scan_clip", 0.1, 100.0, "expected 0.1-100 m");
  e.goal_distance_scale = number("goal_distance_scale", 1e-3, 1e4, "must be a positive number (up to 1e4 m)");
  // Files from before the clip have none: they keep reading distances unclipped.
  e.goal_distance_clip = info.contains("goal_distance_clip")
                             ? number("goal_distance_clip", 0.0, 1e4, "must be 0-1e4 m (0: no clip)")
                             : 0.0;
  e.robot.v_max = number("v_max", 1e-3, 10.0, "expected 0.001-10 m/s");
  e.robot.v_min = number("v_min", -10.0, e.robot.v_max - 1e-6, "expected -10 m/s up to below v_max");
  e.robot.w_max = number("w_max", 1e-3, 20.0, "expected 0.001-20 rad/s");
  // The network's skill inputs are these five in this order; a file naming others is not ours.
  if (info.contains("skill_names") && info.at("skill_names") != nlohmann::json(kSkillNames)) {
    throw InputError(source, "info.skill_names",
                     "is " + info.at("skill_names").dump() + ", expected " + nlohmann::json(kSkillNames).dump());
  }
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

Explanation skill_explanation(const SkillVector& skill) {
  return Explanation{{kSkillNames.begin(), kSkillNames.end()},
                     {skill.begin(), skill.end()},
                     std::pair<double, double>{0.0, kSkillWeightMax}};
}

std::optional<Explanation> SkillAgent::explanation() const { return skill_explanation(skill_); }

}  // namespace hrlnav

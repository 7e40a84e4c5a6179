#include "hrlnav/hierarchy/hrl_agent.hpp"

#include <filesystem>

#include <torch/torch.h>

#include "hrlnav/baselines/baseline_agent.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/install_paths.hpp"
#include "hrlnav/skills/skill_agent.hpp"

namespace hrlnav {

namespace {

constexpr int kHighFeatures = ObservationEncoding::kBaseFeatures;

}  // namespace

SkillVector skill_from_action(const float* a) {
  SkillVector w{};
  for (std::size_t i = 0; i < w.size(); ++i) {
    w[i] = std::clamp((static_cast<double>(a[i]) + 1.0) * 0.5, 0.0, 1.0) * kSkillWeightMax;
  }
  return w;
}

nlohmann::json high_policy_info(const learn::Policy& low, const std::string& low_file, const ObservationEncoding& e,
                                const TravelMemoryConfig& memory) {
  nlohmann::json info = skill_policy_info(e);
  info["kind"] = "high-level";
  info["low_policy"] = low_file;
  info["low_fingerprint"] = low.fingerprint();
  if (!memory.lags.empty()) info["travel_memory"] = to_json(memory);
  return info;
}

TravelMemoryConfig travel_memory_of(const learn::Policy& high) {
  const nlohmann::json& info = high.info();
  if (!info.contains("travel_memory")) return {};
  return travel_memory_from_json(info.at("travel_memory"), high.source());
}

std::shared_ptr<const learn::Policy> load_matching_low_level(const learn::Policy& high, const std::string& low_file) {
  const std::string& source = high.source();
  const nlohmann::json& info = high.info();
  if (info.value("kind", "") != "high-level") throw InputError(source, "info.kind", "not a high-level policy");
  if (!info.contains("low_fingerprint") || !info.at("low_fingerprint").is_string()) {
    throw InputError(source, "info.low_fingerprint", "missing");
  }
  std::filesystem::path file = low_file;
  if (file.empty()) {
    file = info.value("low_policy", "");
    if (file.empty()) throw InputError(source, "info.low_policy", "missing");
    // A low level next to the high-level file wins (models/ ships them together).
    const std::filesystem::path beside = std::filesystem::path(source).parent_path() / file.filename();
    if (file.is_relative() || !std::filesystem::exists(file)) {
      if (std::filesystem::exists(beside)) file = beside;
    }
  }
  auto low = std::make_shared<const learn::Policy>(learn::Policy::load(installed_or_given(file)));
  const std::string expected = info.at("low_fingerprint").get<std::string>();
  if (low->fingerprint() != expected) {
    throw InputError(source, "info.low_fingerprint",
                     "trained with low-level weights " + expected + ", but " + file.string() + " holds " +
                         low->fingerprint() + " (a different skill family)");
  }
  return low;
}

HrlAgent::HrlAgent(std::shared_ptr<const learn::Policy> high, std::shared_ptr<const learn::Policy> low,
                   std::string spec, int rays)
    : high_(std::move(high)),
      low_(std::move(low)),
      encoding_(skill_encoding_of(*low_, rays)),
      spec_(std::move(spec)),
      memory_(travel_memory_of(*high_)) {
  const int features = kHighFeatures + memory_.config().features();
  if (high_->observation().feature_dim != features || high_->action_dim() != 5 ||
      high_->observation().signal_length != rays) {
    throw InputError(high_->source(), "header",
                     "expects " + std::to_string(features) +
                         " features (goal, velocity and its travel memory), 5 actions (a skill vector) and the "
                         "LiDAR's rays");
  }
}

void HrlAgent::reset(std::uint64_t) { memory_.reset(); }

Twist HrlAgent::act(const Observation& obs) {
  const auto rays = static_cast<std::int64_t>(obs.scan.size());
  torch::Tensor signal = torch::empty({1, rays});
  const int remembered = memory_.config().features();
  torch::Tensor high_features = torch::empty({1, kHighFeatures + remembered});
  torch::Tensor features = torch::empty({1, kHighFeatures + 5});
  encoding_.encode_scan(obs, {signal.data_ptr<float>(), static_cast<std::size_t>(rays)});
  const std::span<float> high_in{high_features.data_ptr<float>(), static_cast<std::size_t>(kHighFeatures + remembered)};
  encoding_.encode_features(obs, std::nullopt, high_in.first(kHighFeatures));
  memory_.observe(obs, high_in.subspan(kHighFeatures));
  const torch::Tensor high_action = high_->act(signal, high_features).contiguous();
  last_skill_ = skill_from_action(high_action.data_ptr<float>());
  encoding_.encode_features(obs, last_skill_, {features.data_ptr<float>(), kHighFeatures + 5});
  const torch::Tensor a = low_->act(signal, features).contiguous();
  return encoding_.action_to_twist(a.data_ptr<float>()[0], a.data_ptr<float>()[1]);
}

std::optional<Explanation> HrlAgent::explanation() const { return skill_explanation(last_skill_); }

std::unique_ptr<Agent> make_navigation_agent(const std::string& spec, const AgentContext& context) {
  if (spec.rfind("skill:", 0) == 0) {
    const std::string rest = spec.substr(6);
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0) {
      throw std::invalid_argument("agent '" + spec + "': expected skill:POLICY_FILE:SKILL");
    }
    const SkillVector skill = parse_skill(rest.substr(colon + 1));
    auto policy = std::make_shared<const learn::Policy>(learn::Policy::load(installed_or_given(rest.substr(0, colon))));
    return std::make_unique<SkillAgent>(std::move(policy), skill, spec, context.lidar.rays);
  }
  if (spec.rfind("hrl:", 0) == 0) {
    const std::string rest = spec.substr(4);
    if (rest.empty())
      throw std::invalid_argument("agent '" + spec + "': expected hrl:HIGH_POLICY_FILE[:LOW_POLICY_FILE]");
    const std::size_t colon = rest.find(':');
    const std::string high_file = rest.substr(0, colon);
    const std::string low_file = colon == std::string::npos ? "" : rest.substr(colon + 1);
    auto high = std::make_shared<const learn::Policy>(learn::Policy::load(installed_or_given(high_file)));
    auto low = load_matching_low_level(*high, low_file);
    return std::make_unique<HrlAgent>(std::move(high), std::move(low), spec, context.lidar.rays);
  }
  for (const char* kind : {"long", "gring"}) {
    const std::string prefix = std::string(kind) + ":";
    if (spec.rfind(prefix, 0) != 0) continue;
    const std::string file = spec.substr(prefix.size());
    if (file.empty()) throw std::invalid_argument("agent '" + spec + "': expected " + prefix + "POLICY_FILE");
    auto policy = std::make_shared<const learn::Policy>(learn::Policy::load(installed_or_given(file)));
    return std::make_unique<BaselineAgent>(kind, std::move(policy), spec, context.lidar.rays);
  }
  return make_agent(spec, context);
}

}  // namespace hrlnav

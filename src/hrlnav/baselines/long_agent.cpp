#include "hrlnav/baselines/long_agent.hpp"

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/skills/skill_agent.hpp"

namespace hrlnav {

namespace {
constexpr int kMaxFrames = 16;
}

nlohmann::json long_policy_info(const LongInputs& inputs) {
  nlohmann::json info = skill_policy_info(inputs.encoding);
  info.erase("skill_names");
  info["kind"] = "long";
  info["frames"] = inputs.frames;
  return info;
}

LongInputs long_inputs_of(const learn::Policy& policy, int rays) {
  const nlohmann::json& info = policy.info();
  const std::string& source = policy.source();
  if (info.value("kind", "") != "long") {
    throw InputError(source, "info.kind",
                     "is '" + info.value("kind", "") + "', not a LONG policy (train one with hrlnav train long)");
  }
  LongInputs inputs;
  inputs.encoding = encoding_from_policy_info(info, source);
  if (!info.contains("frames") || !info.at("frames").is_number_integer() || info.at("frames").get<int>() < 1 ||
      info.at("frames").get<int>() > kMaxFrames) {
    throw InputError(source, "info.frames", "missing or not an integer in 1-" + std::to_string(kMaxFrames));
  }
  inputs.frames = info.at("frames").get<int>();
  const learn::ObservationShape shape = policy.observation();
  if (shape.signal_channels != inputs.frames) {
    throw InputError(source, "signal_channels",
                     "the network takes " + std::to_string(shape.signal_channels) + " scans, info.frames says " +
                         std::to_string(inputs.frames));
  }
  if (shape.signal_length != rays) {
    throw InputError(
        source, "signal_length",
        "the network takes " + std::to_string(shape.signal_length) + " rays, this LiDAR has " + std::to_string(rays));
  }
  if (shape.feature_dim != ObservationEncoding::kBaseFeatures || policy.action_dim() != 2) {
    throw InputError(source, "header", "expects 4 features and 2 actions");
  }
  return inputs;
}

LongObserver::LongObserver(const LongInputs& inputs, int rays)
    : inputs_(inputs), history_(inputs.frames, rays), scan_(static_cast<std::size_t>(rays)) {}

void LongObserver::begin(const Observation& obs) {
  inputs_.encoding.encode_scan(obs, scan_);
  history_.reset(scan_);
  last_ = obs;
}

void LongObserver::observe(const Observation& obs) {
  inputs_.encoding.encode_scan(obs, scan_);
  history_.push(scan_);
  last_ = obs;
}

void LongObserver::write(std::span<float> signal, std::span<float> features) const {
  history_.write(signal);
  inputs_.encoding.encode_features(last_, std::nullopt, features);
}

void LongObserver::write_next(const Observation& obs, std::span<float> signal, std::span<float> features) const {
  LongObserver next = *this;
  next.observe(obs);
  next.write(signal, features);
}

LongAgent::LongAgent(std::shared_ptr<const learn::Policy> policy, std::string spec, int rays)
    : policy_(std::move(policy)),
      spec_(std::move(spec)),
      rays_(rays),
      inputs_(long_inputs_of(*policy_, rays)),
      observer_(inputs_, rays) {}

void LongAgent::reset(std::uint64_t /*seed*/) { episode_started_ = false; }

Twist LongAgent::act(const Observation& obs) {
  if (static_cast<int>(obs.scan.size()) != rays_) {
    throw std::invalid_argument("LONG agent: a scan of " + std::to_string(obs.scan.size()) +
                                " rays, its policy takes " + std::to_string(rays_));
  }
  if (episode_started_) {
    observer_.observe(obs);
  } else {
    observer_.begin(obs);
    episode_started_ = true;
  }
  torch::Tensor signal = torch::empty({1, static_cast<std::int64_t>(inputs_.frames) * rays_});
  torch::Tensor features = torch::empty({1, ObservationEncoding::kBaseFeatures});
  observer_.write({signal.data_ptr<float>(), static_cast<std::size_t>(signal.numel())},
                  {features.data_ptr<float>(), static_cast<std::size_t>(features.numel())});
  const torch::Tensor a = policy_->act(signal, features).contiguous();
  return inputs_.encoding.action_to_twist(a.data_ptr<float>()[0], a.data_ptr<float>()[1]);
}

std::unique_ptr<Agent> LongAgent::clone() const {
  auto copy = std::make_unique<LongAgent>(policy_, spec_, rays_);
  return copy;
}

}  // namespace hrlnav

#include "hrlnav/baselines/baseline_agent.hpp"

#include <stdexcept>

#include <torch/torch.h>

#include "hrlnav/baselines/gring_baseline.hpp"
#include "hrlnav/baselines/long_baseline.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/skills/skill_agent.hpp"

namespace hrlnav {

std::unique_ptr<BaselineMethod> baseline_method_of(const std::string& kind, const learn::Policy& policy, int rays) {
  if (kind != "long" && kind != "gring") throw std::invalid_argument("unknown baseline '" + kind + "' (long, gring)");
  const std::string file_kind = policy.info().value("kind", "");
  if (file_kind != kind) {
    throw InputError(policy.source(), "info.kind",
                     "is '" + file_kind + "', not a " + kind + " policy (train one with hrlnav train " + kind + ")");
  }
  if (kind == "long") return std::make_unique<LongMethod>(LongMethod::of(policy, rays));
  return std::make_unique<GringMethod>(GringMethod::of(policy, rays));
}

BaselineAgent::BaselineAgent(const std::string& kind, std::shared_ptr<const learn::Policy> policy, std::string spec,
                             int rays)
    : policy_(std::move(policy)),
      spec_(std::move(spec)),
      rays_(rays),
      method_(baseline_method_of(kind, *policy_, rays)),
      encoding_(encoding_from_policy_info(policy_->info(), policy_->source())),
      inputs_(method_->inputs(rays)) {}

BaselineAgent::BaselineAgent(const BaselineAgent& other)
    : Agent(other),
      policy_(other.policy_),
      spec_(other.spec_),
      rays_(other.rays_),
      method_(baseline_method_of(other.method_->name(), *other.policy_, other.rays_)),
      encoding_(other.encoding_),
      inputs_(other.inputs_->clone()),
      episode_started_(other.episode_started_) {}

void BaselineAgent::reset(std::uint64_t /*seed*/) { episode_started_ = false; }

Twist BaselineAgent::act(const Observation& obs) {
  if (static_cast<int>(obs.scan.size()) != rays_) {
    throw std::invalid_argument(spec_ + ": a scan of " + std::to_string(obs.scan.size()) + " rays, its policy takes " +
                                std::to_string(rays_));
  }
  if (episode_started_) {
    inputs_->observe(obs);
  } else {
    inputs_->begin(obs);
    episode_started_ = true;
  }
  const learn::ObservationShape shape = policy_->observation();
  torch::Tensor signal = torch::empty({1, static_cast<std::int64_t>(shape.signal_channels) * shape.signal_length});
  torch::Tensor features = torch::empty({1, shape.feature_dim});
  inputs_->write({signal.data_ptr<float>(), static_cast<std::size_t>(signal.numel())},
                 {features.data_ptr<float>(), static_cast<std::size_t>(features.numel())});
  const torch::Tensor a = policy_->act(signal, features).contiguous();
  return encoding_.action_to_twist(a.data_ptr<float>()[0], a.data_ptr<float>()[1]);
}

}  // namespace hrlnav

#pragma once
// A PPO-trained baseline deployed: its inputs rebuilt from the policy file, its
// network's deterministic action as the command. Agent specs long:POLICY.pt and
// gring:POLICY.pt.
#include <cstdint>
#include <memory>
#include <string>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/baselines/baseline_method.hpp"
#include "hrlnav/learn/policy.hpp"

namespace hrlnav {

/// The method a policy file of `kind` ("long", "gring") was trained with; InputError
/// naming the file and field when the file is of another kind or does not fit a LiDAR
/// of `rays` rays; std::invalid_argument for an unknown kind.
std::unique_ptr<BaselineMethod> baseline_method_of(const std::string& kind, const learn::Policy& policy, int rays);

class BaselineAgent : public Agent {
 public:
  /// `kind` as baseline_method_of; `spec` names the agent in results.
  BaselineAgent(const std::string& kind, std::shared_ptr<const learn::Policy> policy, std::string spec, int rays);
  BaselineAgent(const BaselineAgent& other);
  std::string spec() const override { return spec_; }
  void reset(std::uint64_t seed) override;
  Twist act(const Observation& obs) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<BaselineAgent>(*this); }

 private:
  std::shared_ptr<const learn::Policy> policy_;
  std::string spec_;
  int rays_;
  std::unique_ptr<BaselineMethod> method_;
  ObservationEncoding encoding_;  ///< the action-to-command mapping
  std::unique_ptr<BaselineInputs> inputs_;
  bool episode_started_ = false;
};

}  // namespace hrlnav

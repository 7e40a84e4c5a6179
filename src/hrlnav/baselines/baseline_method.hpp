#pragma once
// What distinguishes one PPO-trained baseline (LONG, GRING) from another: what its
// network sees, what it is rewarded for, and what its policy files record. The trainer
// (ppo_trainer.hpp) and the deployed agent (baseline_agent.hpp) are shared.
#include <memory>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "hrlnav/learn/networks.hpp"
#include "hrlnav/sim/nav_env.hpp"
#include "hrlnav/skills/observation_encoding.hpp"

namespace hrlnav {

/// One robot's network inputs over an episode.
class BaselineInputs {
 public:
  virtual ~BaselineInputs() = default;
  virtual std::unique_ptr<BaselineInputs> clone() const = 0;
  /// An episode's first observation.
  virtual void begin(const Observation& obs) = 0;
  /// Each later observation.
  virtual void observe(const Observation& obs) = 0;
  /// The inputs now: the signal (channels x rays) and the features.
  virtual void write(std::span<float> signal, std::span<float> features) const = 0;
};

/// One robot's reward over an episode (it may keep state, e.g. how long it stood still).
class BaselineReward {
 public:
  virtual ~BaselineReward() = default;
  virtual std::unique_ptr<BaselineReward> clone() const = 0;
  virtual void begin(const Observation& obs) = 0;
  /// The reward of `step`; `env` is the environment after it, or null where the step
  /// ended the episode (the environment has moved on to the next one).
  virtual double reward(const StepResult& step, const NavEnv* env) = 0;
};

class BaselineMethod {
 public:
  virtual ~BaselineMethod() = default;
  /// "long", "gring": the agent spec's prefix and the policy files' info.kind.
  virtual std::string name() const = 0;
  virtual learn::ObservationShape shape(int rays) const = 0;
  virtual std::unique_ptr<BaselineInputs> inputs(int rays) const = 0;
  virtual std::unique_ptr<BaselineReward> reward(const NavEnvConfig& env) const = 0;
  /// Saved with the weights; the deployed agent rebuilds the inputs from it.
  virtual nlohmann::json policy_info() const = 0;
};

}  // namespace hrlnav

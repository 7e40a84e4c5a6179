#pragma once
// LONG (Long et al. 2018) deployed: its policy sees the last `frames` scans, the goal
// in polar coordinates and its velocity, each encoded as phase 1 encodes them
// (PAPER.md §4), and gives the command directly (no skill, no hierarchy).
// Agent spec: long:POLICY.pt.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/baselines/scan_history.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/observation_encoding.hpp"

namespace hrlnav {

/// What a LONG policy file records about its inputs.
struct LongInputs {
  ObservationEncoding encoding;
  int frames = 3;  ///< consecutive scans (Long et al.: 3)
};

/// The info saved with a LONG policy (kind "long").
nlohmann::json long_policy_info(const LongInputs& inputs);
/// The inputs a policy file was trained with; InputError naming the file and field
/// unless it is a LONG policy for a LiDAR of `rays` rays.
LongInputs long_inputs_of(const learn::Policy& policy, int rays);

/// One robot's LONG inputs over an episode: its scan history and the features of the
/// newest observation, written where the network reads them.
class LongObserver {
 public:
  LongObserver(const LongInputs& inputs, int rays);
  /// An episode's first observation (the history fills with its scan).
  void begin(const Observation& obs);
  void observe(const Observation& obs);
  /// frames * rays values, then the 4 features.
  void write(std::span<float> signal, std::span<float> features) const;
  /// As write(), for `obs` seen next, without changing this observer (a time-limit
  /// bootstrap's final observation).
  void write_next(const Observation& obs, std::span<float> signal, std::span<float> features) const;

 private:
  LongInputs inputs_;
  ScanHistory history_;
  std::vector<float> scan_;
  Observation last_;
};

class LongAgent : public Agent {
 public:
  LongAgent(std::shared_ptr<const learn::Policy> policy, std::string spec, int rays);
  std::string spec() const override { return spec_; }
  void reset(std::uint64_t seed) override;
  Twist act(const Observation& obs) override;
  std::unique_ptr<Agent> clone() const override;

 private:
  std::shared_ptr<const learn::Policy> policy_;
  std::string spec_;
  int rays_;
  LongInputs inputs_;
  LongObserver observer_;
  bool episode_started_ = false;
};

}  // namespace hrlnav

#pragma once
// The hierarchical agent of PAPER.md §5: every step the high-level policy picks
// a skill vector from the scan, velocity and goal; the frozen phase-1 network
// turns (observation, skill) into a velocity command. The skill vector is the
// explanation. A high level trained with a travel memory keeps one here, from the
// observations' velocities. Spec: "hrl:HIGH.pt" (the low level it was trained with) or
// "hrl:HIGH.pt:LOW.pt".
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/hierarchy/travel_memory.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/skill_vector.hpp"

namespace hrlnav {

/// Skill vector from high-level actions in [-1, 1]^5: w = (a + 1) / 2 * 0.2.
SkillVector skill_from_action(const float* action);

/// What a high-level policy file carries: which low level (file and fingerprint), and
/// its travel memory where it has one.
nlohmann::json high_policy_info(const learn::Policy& low, const std::string& low_file,
                                const ObservationEncoding& encoding, const TravelMemoryConfig& memory = {});

/// The travel memory a high-level policy file records (none if it has none); InputError
/// naming the file on a malformed record.
TravelMemoryConfig travel_memory_of(const learn::Policy& high);

/// Loads the low level recorded in `high` (or `low_file` if given), resolving a
/// relative path against the high-level file's folder, and refuses weights whose
/// fingerprint differs from the recorded one (InputError naming the high file).
std::shared_ptr<const learn::Policy> load_matching_low_level(const learn::Policy& high,
                                                             const std::string& low_file = "");

class HrlAgent : public Agent {
 public:
  HrlAgent(std::shared_ptr<const learn::Policy> high, std::shared_ptr<const learn::Policy> low, std::string spec,
           int rays);

  std::string spec() const override { return spec_; }
  void reset(std::uint64_t seed) override;
  Twist act(const Observation& observation) override;
  std::optional<Explanation> explanation() const override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<HrlAgent>(*this); }

 private:
  std::shared_ptr<const learn::Policy> high_, low_;
  ObservationEncoding encoding_;
  std::string spec_;
  TravelMemory memory_;
  SkillVector last_skill_{};
};

/// make_agent() plus the learned agents: "skill:FILE:SKILL", "hrl:HIGH[:LOW]", "long:FILE" and "gring:FILE".
/// Throws std::invalid_argument (bad spec) or InputError (bad file).
std::unique_ptr<Agent> make_navigation_agent(const std::string& spec, const AgentContext& context = {});

}  // namespace hrlnav

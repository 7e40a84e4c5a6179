#pragma once
// A trained phase-1 network driven with a fixed skill vector: spec
// "skill:POLICY_FILE:goal-oriented" or "skill:POLICY_FILE:w=a,b,c,d,e".
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/observation_encoding.hpp"

namespace hrlnav {

/// What a phase-1 policy file carries besides the weights (Policy::info()).
nlohmann::json skill_policy_info(const ObservationEncoding& encoding);
/// Reads the encoding back; InputError naming the file and field if the file is
/// not a skill family for this robot's LiDAR (`rays`).
ObservationEncoding skill_encoding_of(const learn::Policy& policy, int rays);
/// The encoding recorded in a policy file's info (`source` names the file in errors).
ObservationEncoding encoding_from_policy_info(const nlohmann::json& info, const std::string& source);
/// A skill vector as an explanation: the five named weights and their range [0, 0.2].
Explanation skill_explanation(const SkillVector& skill);

class SkillAgent : public Agent {
 public:
  SkillAgent(std::shared_ptr<const learn::Policy> policy, SkillVector skill, std::string spec, int rays);

  std::string spec() const override { return spec_; }
  Twist act(const Observation& observation) override;
  std::optional<Explanation> explanation() const override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<SkillAgent>(*this); }

 private:
  std::shared_ptr<const learn::Policy> policy_;
  ObservationEncoding encoding_;
  SkillVector skill_;
  std::string spec_;
};

}  // namespace hrlnav

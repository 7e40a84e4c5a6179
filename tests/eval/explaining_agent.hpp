#pragma once
// A synthetic agent that explains itself (for testing the explanation plumbing
// before learned agents exist): drives like StraightAgent and reports made-up
// "skill weights" derived from what it sees.
#include <algorithm>

#include "hrlnav/agents/agent.hpp"

namespace hrlnav::testing {

class ExplainingAgent : public Agent {
 public:
  /// `constant`: always the same values, as a fixed-skill agent reports.
  explicit ExplainingAgent(bool constant = false) : constant_(constant) {}
  std::string spec() const override { return constant_ ? "constant" : "explaining"; }
  Twist act(const Observation& obs) override {
    const Twist t = straight_.act(obs);
    if (constant_) {
      last_ = {0.1, 0.2, 0, 0, 0};
      return t;
    }
    const float nearest = obs.scan.empty() ? 25.0F : *std::min_element(obs.scan.begin(), obs.scan.end());
    last_ = {0.2 * std::min(1.0, 1.0 / std::max(0.1, static_cast<double>(nearest))), 0.1, t.v * 0.4, 0.05,
             std::min(0.2, obs.goal_distance / 100.0)};
    return t;
  }
  std::optional<Explanation> explanation() const override {
    return Explanation{{"crash", "progress", "forward", "rotation", "discomfort"}, last_, std::pair{0.0, 0.2}};
  }
  std::unique_ptr<Agent> clone() const override { return std::make_unique<ExplainingAgent>(*this); }

 private:
  bool constant_ = false;
  StraightAgent straight_{RobotConfig{}};
  std::vector<double> last_ = std::vector<double>(5, 0.0);
};

}  // namespace hrlnav::testing

#pragma once
// An agent that always proposes the same command, for the tests of the layers that
// wrap an agent (rotation shim, back-up recovery): it counts its calls and explains
// itself with that count, so a test sees that the layer asked it every step.
#include <memory>
#include <string>

#include "hrlnav/agents/agent.hpp"

namespace hrlnav::testing {

class ConstantAgent : public Agent {
 public:
  explicit ConstantAgent(Twist cmd) : cmd_(cmd) {}
  std::string spec() const override { return "constant"; }
  Twist act(const Observation&) override {
    ++calls_;
    return cmd_;
  }
  std::optional<Explanation> explanation() const override { return Explanation{{"calls"}, {double(calls_)}}; }
  std::unique_ptr<Agent> clone() const override { return std::make_unique<ConstantAgent>(*this); }

 private:
  Twist cmd_;
  int calls_ = 0;
};

/// An observation with this scan and goal (distance, bearing); velocity `applied`.
inline Observation seeing(const std::vector<float>& scan, double goal_distance, double goal_angle, Twist applied = {}) {
  Observation o;
  o.scan = scan;
  o.velocity = applied;
  o.goal_distance = goal_distance;
  o.goal_angle = goal_angle;
  return o;
}

}  // namespace hrlnav::testing

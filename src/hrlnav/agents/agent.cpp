#include "hrlnav/agents/agent.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hrlnav {

Twist RandomAgent::act(const Observation&) {
  return {rng_.uniform(robot_.v_min, robot_.v_max), rng_.uniform(-robot_.w_max, robot_.w_max)};
}

Twist StraightAgent::act(const Observation& obs) {
  // Proportional heading control; slow down while the goal is far off the nose.
  const double w = std::clamp(2.0 * obs.goal_angle, -robot_.w_max, robot_.w_max);
  const double v = std::abs(obs.goal_angle) < 0.5 ? robot_.v_max : robot_.v_min;
  return {v, w};
}

std::unique_ptr<Agent> make_agent(const std::string& spec, const RobotConfig& robot) {
  if (spec == "idle") return std::make_unique<IdleAgent>();
  if (spec == "random") return std::make_unique<RandomAgent>(robot);
  if (spec == "straight") return std::make_unique<StraightAgent>(robot);
  throw std::invalid_argument("unknown agent '" + spec + "' (available: idle, random, straight)");
}

}  // namespace hrlnav

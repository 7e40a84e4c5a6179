#include "hrlnav/agents/agent.hpp"

#include "hrlnav/agents/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hrlnav {

AgentLayer::AgentLayer(std::unique_ptr<Agent> agent, const std::string& layer) : inner_(std::move(agent)) {
  if (!inner_) throw std::invalid_argument(layer + ": no agent to wrap");
}

std::vector<LayerReport> layer_reports(const Agent& agent) {
  std::vector<LayerReport> reports;
  for (const Agent* a = &agent; a != nullptr; a = a->wrapped()) {
    if (const auto* layer = dynamic_cast<const AgentLayer*>(a)) reports.insert(reports.begin(), layer->report());
  }
  return reports;
}

Twist RandomAgent::act(const Observation&) {
  return {rng_.uniform(robot_.v_min, robot_.v_max), rng_.uniform(-robot_.w_max, robot_.w_max)};
}

Twist StraightAgent::act(const Observation& obs) {
  // Proportional heading control; slow down while the goal is far off the nose.
  const double w = std::clamp(2.0 * obs.goal_angle, -robot_.w_max, robot_.w_max);
  const double v = std::abs(obs.goal_angle) < 0.5 ? robot_.v_max : robot_.v_min;
  return {v, w};
}

std::unique_ptr<Agent> make_agent(const std::string& spec, const AgentContext& context) {
  if (spec == "idle") return std::make_unique<IdleAgent>();
  if (spec == "random") return std::make_unique<RandomAgent>(context.robot);
  if (spec == "straight") return std::make_unique<StraightAgent>(context.robot);
  if (spec == "dwa" || spec.rfind("dwa:", 0) == 0) {
    return std::make_unique<DwaAgent>(parse_dwa_config(spec.size() > 4 ? spec.substr(4) : ""), context, spec);
  }
  throw std::invalid_argument("unknown agent '" + spec + "' (available: idle, random, straight, dwa[:key=value,...])");
}

}  // namespace hrlnav

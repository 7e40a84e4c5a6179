#include "hrlnav/agents/rotation_shim.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hrlnav {

void validate(const RotationShimConfig& c) {
  auto fail = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("rotation shim: " + field + " " + why);
  };
  auto finite_at_least = [](double v, double low) { return std::isfinite(v) && v >= low; };
  if (!finite_at_least(c.stop_angle_rad, 0.0) || c.stop_angle_rad > std::numbers::pi) {
    fail("stop_angle_rad", "must be in [0, pi] rad");
  }
  if (!finite_at_least(c.start_angle_rad, c.stop_angle_rad) || c.start_angle_rad > std::numbers::pi) {
    fail("start_angle_rad", "must be in [stop_angle_rad, pi] rad");
  }
  if (!(c.turn_rate > 0.0) || !std::isfinite(c.turn_rate)) fail("turn_rate", "must be a positive number of rad/s");
  if (!finite_at_least(c.margin_m, 0.0)) fail("margin_m", "must be a non-negative number of metres");
  if (!(c.horizon_s > 0.0) || !std::isfinite(c.horizon_s)) fail("horizon_s", "must be a positive number of seconds");
  if (!finite_at_least(c.min_goal_distance_m, 0.0))
    fail("min_goal_distance_m", "must be a non-negative number of metres");
  if (!(c.scan_range_m > 0.0) || !std::isfinite(c.scan_range_m))
    fail("scan_range_m", "must be a positive number of metres");
}

namespace {

const RotationShimConfig& validated(const RotationShimConfig& c) {
  validate(c);
  return c;
}

}  // namespace

RotationShimAgent::RotationShimAgent(std::unique_ptr<Agent> agent, const RotationShimConfig& config,
                                     const AgentContext& context)
    : AgentLayer(std::move(agent), "RotationShimAgent"),
      config_(validated(config)),
      robot_(context.robot),
      rollout_(context.robot, context.lidar) {}

void RotationShimAgent::reset(std::uint64_t seed) {
  inner().reset(seed);
  engaged_ = false;
  turning_ = false;
  turns_ = 0;
}

Twist RotationShimAgent::act(const Observation& observation) {
  const Twist proposal = inner().act(observation);
  turning_ = false;
  const double bearing = std::abs(observation.goal_angle);
  if (observation.goal_distance < config_.min_goal_distance_m || bearing <= config_.stop_angle_rad) {
    engaged_ = false;
    return proposal;
  }
  rollout_.set_scan(observation.scan, config_.scan_range_m);
  const double required = rollout_.required_clearance(robot_.collision, config_.margin_m);
  const auto keeps_clear = [&](const Twist& cmd) {
    return rollout_.keeps_clear(cmd, config_.horizon_s, robot_.dt, robot_.collision, required);
  };
  // Engaged far off the goal's bearing, and also nearer to it when the policy's own
  // command is blocked (it would stand at a door jamb, facing past the door).
  if (bearing > config_.start_angle_rad || (config_.turn_when_blocked && !keeps_clear(proposal))) engaged_ = true;
  if (!engaged_) return proposal;
  const double rate = std::min(config_.turn_rate, robot_.w_max);
  const Twist turn{0.0, observation.goal_angle > 0.0 ? rate : -rate};
  if (!keeps_clear(turn)) return proposal;  // no room to turn here: the policy drives on
  turning_ = true;
  ++turns_;
  return turn;
}

LayerReport RotationShimAgent::report() const {
  return {"rotation_shim",
          "+shim",
          {{"start_angle_rad", config_.start_angle_rad},
           {"stop_angle_rad", config_.stop_angle_rad},
           {"turn_when_blocked", config_.turn_when_blocked ? 1.0 : 0.0},
           {"margin_m", config_.margin_m},
           {"turn_rate_rad_s", config_.turn_rate}},
          {{"shim_turns", "share_of_steps_turning", true, turns_}}};
}

}  // namespace hrlnav

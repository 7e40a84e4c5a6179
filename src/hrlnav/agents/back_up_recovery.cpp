#include "hrlnav/agents/back_up_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hrlnav {

void validate(const BackUpConfig& c) {
  auto fail = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("back-up recovery: " + field + " " + why);
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(c.stuck_time_s)) fail("stuck_time_s", "must be a positive number of seconds");
  if (!non_negative(c.stuck_distance_m)) fail("stuck_distance_m", "must be a non-negative number of metres");
  if (!non_negative(c.stuck_turn_rad)) fail("stuck_turn_rad", "must be a non-negative number of radians");
  if (!positive(c.speed)) fail("speed", "must be a positive number of m/s (backwards)");
  if (!positive(c.distance_m)) fail("distance_m", "must be a positive number of metres");
  if (!non_negative(c.turn_rate)) fail("turn_rate", "must be a non-negative number of rad/s");
  if (!non_negative(c.margin_m)) fail("margin_m", "must be a non-negative number of metres");
  if (!positive(c.horizon_s)) fail("horizon_s", "must be a positive number of seconds");
  if (!positive(c.scan_range_m)) fail("scan_range_m", "must be a positive number of metres");
  if (!non_negative(c.people_wait_s)) fail("people_wait_s", "must be a non-negative number of seconds (0: off)");
  if (c.people_wait_s > 0.0 && c.people_wait_s < c.stuck_time_s) {
    fail("people_wait_s", "must be at least stuck_time_s (it is the whole wait), or 0");
  }
  validate(c.people);
}

namespace {

const BackUpConfig& validated(const BackUpConfig& c, const RobotConfig& robot) {
  validate(c);
  if (c.speed > robot.reverse_max + 1e-9) {
    throw std::invalid_argument("back-up recovery: speed " + std::to_string(c.speed) +
                                " m/s exceeds the robot's reverse_max (" + std::to_string(robot.reverse_max) +
                                " m/s): this base may not back up that fast");
  }
  return c;
}

}  // namespace

BackUpRecoveryAgent::BackUpRecoveryAgent(std::unique_ptr<Agent> agent, const BackUpConfig& config,
                                         const AgentContext& context)
    : AgentLayer(std::move(agent), "BackUpRecoveryAgent"),
      config_(validated(config, context.robot)),
      robot_(context.robot),
      rollout_(context.robot, context.lidar),
      people_(context.lidar, config_.people) {}

void BackUpRecoveryAgent::reset(std::uint64_t seed) {
  inner().reset(seed);
  applied_.clear();
  left_m_ = 0.0;
  backing_ = false;
  recoveries_ = 0;
  steps_ = 0;
  people_waits_ = 0;
  people_.clear();
  rest_moved_m_ = 0.0;
  rest_pose_ = {};
  someone_moved_ = waiting_ = false;
}

std::size_t BackUpRecoveryAgent::window(double seconds) const {
  return static_cast<std::size_t>(std::max(1L, std::lround(seconds / robot_.dt)));
}

bool BackUpRecoveryAgent::stuck(std::size_t steps) const {
  if (applied_.size() < steps) return false;
  double moved = 0.0;
  double turned = 0.0;
  for (auto t = applied_.end() - static_cast<std::ptrdiff_t>(steps); t != applied_.end(); ++t) {
    moved += std::abs(t->v) * robot_.dt;
    turned += std::abs(t->w) * robot_.dt;
  }
  return moved < config_.stuck_distance_m && turned < config_.stuck_turn_rad;
}

void BackUpRecoveryAgent::watch(const Observation& observation) {
  rest_moved_m_ += std::abs(observation.velocity.v) * robot_.dt;
  rest_pose_ = integrate(rest_pose_, observation.velocity, robot_);
  if (!people_.has_reference() || rest_moved_m_ > config_.stuck_distance_m ||
      std::abs(rest_pose_.theta) > config_.stuck_turn_rad) {
    people_.rest(observation.scan);
    rest_moved_m_ = 0.0;
    rest_pose_ = {};
    someone_moved_ = false;
  } else if (!someone_moved_) {
    someone_moved_ = people_.changed(observation.scan, rest_pose_);
  }
}

Twist BackUpRecoveryAgent::act(const Observation& observation) {
  const Twist proposal = inner().act(observation);
  const bool wait_for_people = config_.people_wait_s > 0.0;
  applied_.push_back(observation.velocity);
  while (applied_.size() > window(wait_for_people ? config_.people_wait_s : config_.stuck_time_s)) {
    applied_.pop_front();
  }
  if (wait_for_people) watch(observation);

  if (left_m_ <= 0.0 && stuck(window(config_.stuck_time_s))) {
    // Someone in the way gets the longer wait to walk round; a jamb does not.
    const bool wait = wait_for_people && someone_moved_ && !stuck(window(config_.people_wait_s));
    if (wait && !waiting_) ++people_waits_;
    waiting_ = wait;
    if (!wait) {
      left_m_ = config_.distance_m;
      ++recoveries_;
    }
  } else {
    waiting_ = false;
  }
  backing_ = false;
  if (left_m_ <= 0.0) return proposal;

  rollout_.set_scan(observation.scan, config_.scan_range_m);
  const double required = rollout_.required_clearance(robot_.collision, config_.margin_m);
  const auto keeps_clear = [&](const Twist& cmd) {
    return rollout_.keeps_clear(cmd, config_.horizon_s, robot_.dt, robot_.collision, required);
  };
  // Turning while backing swings the nose towards the goal; straight back if that
  // does not keep clear, then turning the other way; the recovery ends where none does.
  const double w = std::clamp(observation.goal_angle, -config_.turn_rate, config_.turn_rate);
  const Twist turning{-config_.speed, w};
  const Twist straight{-config_.speed, 0.0};
  const Twist away{-config_.speed, w >= 0.0 ? -config_.turn_rate : config_.turn_rate};
  Twist cmd;
  if (keeps_clear(turning)) {
    cmd = turning;
  } else if (keeps_clear(straight)) {
    cmd = straight;
  } else if (keeps_clear(away)) {
    cmd = away;
  } else {
    left_m_ = 0.0;
    applied_.clear();  // stuck again only after another full window
    return proposal;
  }
  left_m_ -= config_.speed * robot_.dt;
  if (left_m_ <= 0.0) applied_.clear();
  backing_ = true;
  ++steps_;
  return cmd;
}

LayerReport BackUpRecoveryAgent::report() const {
  // One that waits longer for people before backing up is a different recovery: labelled apart.
  return {"back_up",
          config_.people_wait_s > 0.0 ? "+backup+wait" : "+backup",
          {{"stuck_time_s", config_.stuck_time_s},
           {"distance_m", config_.distance_m},
           {"speed_m_s", config_.speed},
           {"margin_m", config_.margin_m},
           {"people_wait_s", config_.people_wait_s}},
          {{"back_ups", "back_ups_per_episode", false, recoveries_},
           {"back_up_steps", "share_of_steps_backing", true, steps_},
           {"people_waits", "people_waits_per_episode", false, people_waits_}}};
}

}  // namespace hrlnav

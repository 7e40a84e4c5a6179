#include "hrlnav/agents/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace hrlnav {

DwaConfig parse_dwa_config(const std::string& overrides) {
  DwaConfig c;
  std::stringstream ss(overrides);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("dwa: expected key=value, got '" + item + "'");
    const std::string key = item.substr(0, eq);
    double value = 0.0;
    try {
      std::size_t used = 0;
      value = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("trailing text");
      if (!std::isfinite(value)) throw std::invalid_argument("not finite");
    } catch (const std::exception&) {
      throw std::invalid_argument("dwa: '" + key + "' needs a finite number, got '" + item.substr(eq + 1) + "'");
    }
    if (key == "sim_time")
      c.sim_time = value;
    else if (key == "sim_step")
      c.sim_step = value;
    else if (key == "v_samples")
      c.v_samples = static_cast<int>(value);
    else if (key == "w_samples")
      c.w_samples = static_cast<int>(value);
    else if (key == "acc_v")
      c.acc_v = value;
    else if (key == "acc_w")
      c.acc_w = value;
    else if (key == "goal_bias")
      c.goal_bias = value;
    else if (key == "heading_bias")
      c.heading_bias = value;
    else if (key == "obstacle_bias")
      c.obstacle_bias = value;
    else if (key == "speed_bias")
      c.speed_bias = value;
    else if (key == "safety_margin")
      c.safety_margin = value;
    else if (key == "scan_range")
      c.scan_range = value;
    else if (key == "turn_room_bias")
      c.turn_room_bias = value;
    else if (key == "stuck_time")
      c.stuck_time = value;
    else if (key == "stuck_progress")
      c.stuck_progress = value;
    else if (key == "escape_distance")
      c.escape_distance = value;
    else if (key == "escape_time")
      c.escape_time = value;
    else
      throw std::invalid_argument("dwa: unknown parameter '" + key + "'");
  }
  if (c.sim_time <= 0 || c.sim_step <= 0 || c.v_samples < 1 || c.w_samples < 1 || c.acc_v <= 0 || c.acc_w <= 0) {
    throw std::invalid_argument("dwa: sim_time, sim_step, samples and accelerations must be positive");
  }
  // Bounds on the work per step: sim_time / sim_step rollout steps for each sample.
  if (c.sim_time > 30 || c.sim_time / c.sim_step > 1000 || c.v_samples > 200 || c.w_samples > 200) {
    throw std::invalid_argument(
        "dwa: at most sim_time 30 s, 1000 rollout steps (sim_time / sim_step) and 200 samples "
        "per axis");
  }
  return c;
}

DwaAgent::DwaAgent(const DwaConfig& config, const AgentContext& context, std::string spec)
    : config_(config), context_(context), spec_(std::move(spec)), rollout_(context.robot, context.lidar) {}

void DwaAgent::reset(std::uint64_t) {
  odom_ = {};
  recent_goal_distance_.clear();
  escaping_ = false;
  escape_steps_ = 0;
}

void DwaAgent::update_recovery(const Observation& obs) {
  const RobotConfig& rc = context_.robot;
  odom_ = integrate(odom_, obs.velocity, rc);  // where the last command took us
  const auto window = static_cast<std::size_t>(std::max(1.0, std::round(config_.stuck_time / rc.dt)));
  recent_goal_distance_.push_back(obs.goal_distance);
  if (recent_goal_distance_.size() > window) recent_goal_distance_.erase(recent_goal_distance_.begin());
  if (escaping_) {
    ++escape_steps_;
    if (distance(odom_.position(), escape_start_) >= config_.escape_distance ||
        escape_steps_ * rc.dt >= config_.escape_time) {
      escaping_ = false;
      recent_goal_distance_.clear();
    }
    return;
  }
  if (recent_goal_distance_.size() < window) return;
  const auto [lo, hi] = std::minmax_element(recent_goal_distance_.begin(), recent_goal_distance_.end());
  if (*hi - *lo >= config_.stuck_progress) return;
  // Stuck: pick the side (relative to the goal bearing) with more room.
  double left = 0.0;
  double right = 0.0;
  for (std::size_t i = 0; i < obs.scan.size() && i < rollout_.rays(); ++i) {
    const Vec2 ray = rollout_.ray_direction(i);
    const double rel = wrap_angle(std::atan2(ray.y, ray.x) - obs.goal_angle);
    if (rel > 0.5 && rel < 2.6) left += obs.scan[i];
    if (rel < -0.5 && rel > -2.6) right += obs.scan[i];
  }
  const double side = left >= right ? 1.0 : -1.0;
  escaping_ = true;
  escape_steps_ = 0;
  escape_start_ = odom_.position();
  escape_heading_ = wrap_angle(odom_.theta + obs.goal_angle + side * std::numbers::pi / 2);
}

double DwaAgent::rollout_clearance(double v, double w, Pose2& end) const {
  const Rect footprint = grown(context_.robot.collision, config_.safety_margin);
  return rollout_.clearance({v, w}, config_.sim_time, config_.sim_step, footprint, &end);
}

double DwaAgent::turn_room_deficit(const Pose2& pose) const {
  const Rect& c = context_.robot.collision;
  const double d = context_.robot.rotation_center_offset;
  const double radius = std::hypot(std::max(std::abs(c.x_min - d), std::abs(c.x_max - d)),
                                   std::max(std::abs(c.y_min), std::abs(c.y_max))) +
                        config_.safety_margin;
  const Vec2 centre = pose.transform({d, 0.0});
  double deficit = 0.0;
  for (const Vec2& p : rollout_.points()) deficit = std::max(deficit, radius - distance(p, centre));
  return deficit;
}

Twist DwaAgent::act(const Observation& obs) {
  const RobotConfig& rc = context_.robot;
  rollout_.set_scan(obs.scan, config_.scan_range);
  // The dynamic window: reachable from the current velocity within one control
  // period, inside the limits.
  const double dt = rc.dt;
  const Twist now = obs.velocity;
  window_ = {std::max(rc.v_min, now.v - config_.acc_v * dt), std::min(rc.v_max, now.v + config_.acc_v * dt),
             std::max(-rc.w_max, now.w - config_.acc_w * dt), std::min(rc.w_max, now.w + config_.acc_w * dt)};
  const Vec2 goal{obs.goal_distance * std::cos(obs.goal_angle), obs.goal_distance * std::sin(obs.goal_angle)};
  update_recovery(obs);
  const double escape_bearing = wrap_angle(escape_heading_ - odom_.theta);  // in the robot frame

  double best_cost = std::numeric_limits<double>::infinity();
  Twist best{0.0, 0.0};
  bool found = false;
  for (int iv = 0; iv < config_.v_samples; ++iv) {
    const double v = config_.v_samples == 1
                         ? window_.v_hi
                         : window_.v_lo + (window_.v_hi - window_.v_lo) * iv / (config_.v_samples - 1);
    for (int iw = 0; iw < config_.w_samples; ++iw) {
      const double w = config_.w_samples == 1
                           ? 0.5 * (window_.w_lo + window_.w_hi)
                           : window_.w_lo + (window_.w_hi - window_.w_lo) * iw / (config_.w_samples - 1);
      Pose2 end;
      const double clearance = rollout_clearance(v, w, end);
      if (clearance < 0.0) continue;  // would collide
      const Vec2 to_goal = goal - end.position();
      double cost = config_.obstacle_bias / std::max(clearance, 1e-3) - config_.speed_bias * v +
                    config_.turn_room_bias * turn_room_deficit(end);
      if (escaping_) {  // progress along the escape direction instead of towards the goal
        const Vec2 escape_dir{std::cos(escape_bearing), std::sin(escape_bearing)};
        cost += -config_.goal_bias * end.position().dot(escape_dir) +
                config_.heading_bias * std::abs(wrap_angle(escape_bearing - end.theta));
      } else {
        cost += config_.goal_bias * to_goal.norm() +
                config_.heading_bias * std::abs(wrap_angle(std::atan2(to_goal.y, to_goal.x) - end.theta));
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = {v, w};
        found = true;
      }
    }
  }
  if (!found) {
    // Every rollout collides: stop and turn towards the goal side, within the window.
    best = {window_.v_lo, std::clamp(obs.goal_angle >= 0 ? rc.w_max : -rc.w_max, window_.w_lo, window_.w_hi)};
  }
  return best;
}

}  // namespace hrlnav

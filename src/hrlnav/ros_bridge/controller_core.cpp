#include "hrlnav/ros_bridge/controller_core.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "hrlnav/hierarchy/hrl_agent.hpp"

namespace hrlnav::ros_bridge {

std::vector<float> resample_scan(const LaserScanData& scan, int rays, double max_range) {
  std::vector<float> out(static_cast<std::size_t>(std::max(rays, 0)), static_cast<float>(max_range));
  const auto n = static_cast<long>(scan.ranges.size());
  if (n == 0 || !(std::abs(scan.angle_increment) > 0.0F) || !std::isfinite(scan.angle_increment) ||
      !std::isfinite(scan.angle_min)) {
    return out;
  }
  const double two_pi = 2.0 * std::numbers::pi;
  const double inc = std::abs(static_cast<double>(scan.angle_increment));
  const double dir = scan.angle_increment > 0.0F ? 1.0 : -1.0;  // scans may turn either way
  const double period = two_pi / inc;                             // source indices per full turn
  for (int i = 0; i < rays; ++i) {
    const double target = -std::numbers::pi + two_pi * i / rays;
    // Fractional source index of the target direction, in [0, period).
    double k = std::fmod(dir * (target - scan.angle_min), two_pi);
    if (k < 0.0) k += two_pi;
    k /= inc;
    auto idx = static_cast<long>(std::lround(k));
    double err = std::abs(k - static_cast<double>(idx));
    if (idx >= n) {  // just before the first ray (or past the last): try ray 0 from below
      const double k0 = k - period;
      if (std::abs(k0) > 0.5 + 1e-6) continue;
      idx = 0;
      err = std::abs(k0);
    }
    if (err > 0.5 + 1e-6) continue;  // a direction the scan does not cover
    const float r = scan.ranges[static_cast<std::size_t>(idx)];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max || r <= 0.0F) continue;
    out[static_cast<std::size_t>(i)] = std::min(r, static_cast<float>(max_range));
  }
  return out;
}

struct ControllerCore::Impl {
  ControllerSettings settings;
  AgentContext context;
  std::unique_ptr<Agent> agent;
  std::optional<LaserScanData> scan;
  std::optional<OdomData> odom;
  std::optional<Vec2> goal;
  Twist last_command;
  bool goal_reached = false;
};

ControllerCore::ControllerCore(const ControllerSettings& settings) : impl_(std::make_unique<Impl>()) {
  if (!(settings.timeout_s > 0.0) || !(settings.goal_tolerance > 0.0)) {
    throw std::invalid_argument("controller: timeout and goal_tolerance must be positive");
  }
  impl_->settings = settings;
  impl_->agent = make_navigation_agent(settings.agent, impl_->context);
  impl_->agent->reset(0);
}

ControllerCore::~ControllerCore() = default;

const ControllerSettings& ControllerCore::settings() const noexcept { return impl_->settings; }

void ControllerCore::on_scan(const LaserScanData& scan) { impl_->scan = scan; }
void ControllerCore::on_odom(const OdomData& odom) { impl_->odom = odom; }

void ControllerCore::set_goal(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;  // a broken goal is ignored, the old one stays
  impl_->goal = Vec2{x, y};
  impl_->goal_reached = false;
  impl_->agent->reset(0);
}

ControlOutput ControllerCore::update(double now) {
  Impl& s = *impl_;
  ControlOutput out;
  const auto stop = [&](const std::string& why) {
    out = ControlOutput{};
    out.reason = why;
    s.last_command = {};
    return out;
  };
  if (!s.goal) return stop("no goal");
  if (!s.scan) return stop("no scan");
  if (!s.odom) return stop("no odometry");
  if (now - s.scan->stamp > s.settings.timeout_s) return stop("stale scan");
  if (now - s.odom->stamp > s.settings.timeout_s) return stop("stale odometry");
  const Pose2 pose{s.odom->x, s.odom->y, s.odom->yaw};
  const Vec2 rel = *s.goal - pose.position();
  if (s.goal_reached || rel.norm() < s.settings.goal_tolerance) {
    s.goal_reached = true;
    return stop("goal reached");
  }
  Observation obs;
  obs.scan = resample_scan(*s.scan, s.context.lidar.rays, s.context.lidar.max_range);
  obs.velocity = s.last_command;
  aim_at(obs, pose, *s.goal);
  Twist cmd;
  try {
    cmd = s.agent->act(obs);
  } catch (const std::exception& e) {
    return stop(std::string("agent error: ") + e.what());
  }
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) return stop("agent error: non-finite command");
  const RobotConfig& rc = s.context.robot;
  cmd.v = std::clamp(cmd.v, rc.v_min, rc.v_max);
  cmd.w = std::clamp(cmd.w, -rc.w_max, rc.w_max);
  s.last_command = cmd;
  out.v = cmd.v;
  out.w = cmd.w;
  out.driving = true;
  out.reason = "driving";
  if (const auto ex = s.agent->explanation()) {
    out.explanation_names = ex->names;
    out.explanation = ex->values;
  }
  return out;
}

}  // namespace hrlnav::ros_bridge

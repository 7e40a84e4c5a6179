#include "hrlnav/ros_bridge/controller_core.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "hrlnav/deploy/deployment_profile.hpp"
#include "hrlnav/planning/route_guide.hpp"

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
  const double period = two_pi / inc;                           // source indices per full turn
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

namespace {

OccupancyGrid to_grid(const MapData& map, int occupied_threshold) {
  if (map.width <= 0 || map.height <= 0)
    throw std::invalid_argument("controller: map width and height must be positive");
  if (!(map.resolution > 0.0) || !std::isfinite(map.resolution)) {
    throw std::invalid_argument("controller: map resolution must be a positive number of metres");
  }
  if (!std::isfinite(map.origin_x) || !std::isfinite(map.origin_y))
    throw std::invalid_argument("controller: map origin must be finite");
  if (map.cells.size() != static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height)) {
    throw std::invalid_argument("controller: map has " + std::to_string(map.cells.size()) +
                                " cells, width x height is " +
                                std::to_string(static_cast<long long>(map.width) * map.height));
  }
  OccupancyGrid grid(GridGeometry{map.width, map.height, map.resolution, {map.origin_x, map.origin_y}});
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    const std::int8_t c = map.cells[i];
    grid.cells()[i] = c < 0 || c >= occupied_threshold ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  }
  return grid;
}

}  // namespace

struct ControllerCore::Impl {
  ControllerSettings settings;
  DeploymentProfile profile;
  AgentContext context;
  std::unique_ptr<Agent> agent;
  std::optional<LaserScanData> scan;
  std::optional<OdomData> odom;
  std::optional<Vec2> goal;
  bool goal_in_map = false;
  Twist last_command;
  bool goal_reached = false;
  // Route guide (planning on the last map), where odom lies on the map, and whether the route is current.
  std::unique_ptr<RouteGuide> guide;
  std::optional<Pose2> map_to_odom;
  bool route_planned = false;
  int replans_seen = 0;
};

ControllerCore::ControllerCore(const ControllerSettings& settings) : impl_(std::make_unique<Impl>()) {
  if (!(settings.timeout_s > 0.0) || !(settings.goal_tolerance > 0.0)) {
    throw std::invalid_argument("controller: timeout and goal_tolerance must be positive");
  }
  impl_->profile = load_deployment_profile(settings.deploy, settings.deploy_settings);
  if (impl_->profile.route && (settings.occupied_threshold < 1 || settings.occupied_threshold > 100)) {
    throw std::invalid_argument("controller: occupied_threshold must be in [1, 100]");
  }
  impl_->settings = settings;
  impl_->context.robot = deployed_robot(impl_->context.robot, impl_->profile);
  impl_->agent = make_deployed_agent(settings.agent, impl_->context, impl_->profile);
  impl_->agent->reset(0);
}

ControllerCore::~ControllerCore() = default;

const ControllerSettings& ControllerCore::settings() const noexcept { return impl_->settings; }

bool ControllerCore::route_guide() const noexcept { return impl_->profile.route.has_value(); }

void ControllerCore::on_scan(const LaserScanData& scan) { impl_->scan = scan; }
void ControllerCore::on_odom(const OdomData& odom) { impl_->odom = odom; }

void ControllerCore::set_goal(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;  // a broken goal is ignored, the old one stays
  impl_->goal = Vec2{x, y};
  impl_->goal_in_map = false;
  impl_->goal_reached = false;
  impl_->route_planned = false;
  impl_->agent->reset(0);
}

void ControllerCore::set_map_goal(double x, double y) {
  set_goal(x, y);
  if (std::isfinite(x) && std::isfinite(y)) impl_->goal_in_map = true;
}

void ControllerCore::set_map(const MapData& map) {
  if (!impl_->profile.route) return;
  const OccupancyGrid grid = to_grid(map, impl_->settings.occupied_threshold);
  impl_->guide = std::make_unique<RouteGuide>(grid, *impl_->profile.route);
  impl_->route_planned = false;
}

void ControllerCore::set_map_to_odom(double x, double y, double yaw) {
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw)) impl_->map_to_odom = Pose2{x, y, yaw};
}

void ControllerCore::clear_map_to_odom() { impl_->map_to_odom.reset(); }

ControlOutput ControllerCore::update(double now) {
  Impl& s = *impl_;
  ControlOutput out;
  const auto stop = [&](const std::string& why) {
    ControlOutput stopped;
    stopped.reason = why;
    stopped.route_changed = out.route_changed;  // a route planned before the stop is still news
    stopped.route = std::move(out.route);
    out = std::move(stopped);
    s.last_command = {};
    return out;
  };
  if (!s.goal) return stop("no goal");
  if (!s.scan) return stop("no scan");
  if (!s.odom) return stop("no odometry");
  if (now - s.scan->stamp > s.settings.timeout_s) return stop("stale scan");
  if (now - s.odom->stamp > s.settings.timeout_s) return stop("stale odometry");
  const Pose2 pose{s.odom->x, s.odom->y, s.odom->yaw};
  const bool need_map_pose = s.profile.route.has_value() || s.goal_in_map;
  if (s.profile.route.has_value() && !s.guide) return stop("no map");
  if (need_map_pose && !s.map_to_odom) return stop("no map pose");
  // The goal and (with the route guide) the waypoint, in the odometry frame.
  const Vec2 goal = s.goal_in_map ? s.map_to_odom->inverse_transform(*s.goal) : *s.goal;
  if (s.goal_reached || distance(goal, pose.position()) < s.settings.goal_tolerance) {
    s.goal_reached = true;
    return stop("goal reached");
  }
  Vec2 target = goal;
  if (s.profile.route) {
    const Vec2 robot_on_map = s.map_to_odom->transform(pose.position());
    if (!s.route_planned) {
      // After a new goal or map; while none exists, again on every update.
      if (!s.guide->reset(robot_on_map, s.map_to_odom->transform(goal))) return stop("no route to goal");
      s.route_planned = true;
      s.replans_seen = -1;
    }
    const Vec2 waypoint = s.guide->target(robot_on_map);
    if (s.guide->replans() != s.replans_seen) {
      s.replans_seen = s.guide->replans();
      out.route_changed = true;
      for (const Vec2 p : s.guide->route()) out.route.emplace_back(p.x, p.y);
    }
    out.has_waypoint = true;
    out.waypoint_x = waypoint.x;
    out.waypoint_y = waypoint.y;
    target = s.map_to_odom->inverse_transform(waypoint);
  }
  Observation obs;
  obs.scan = resample_scan(*s.scan, s.context.lidar.rays, s.context.lidar.max_range);
  obs.velocity = s.last_command;
  aim_at(obs, pose, target);
  Twist cmd;
  try {
    cmd = s.agent->act(obs);
  } catch (const std::exception& e) {
    return stop(std::string("agent error: ") + e.what());
  }
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) return stop("agent error: non-finite command");
  cmd = clip_twist(cmd, s.context.robot).twist;  // finite: checked above
  s.last_command = cmd;
  out.v = cmd.v;
  out.w = cmd.w;
  out.driving = true;
  out.reason = "driving";
  if (const auto* shim = find_layer<RotationShimAgent>(*s.agent)) out.shim_turning = shim->turning();
  if (const auto* back_up = find_layer<BackUpRecoveryAgent>(*s.agent)) out.backing_up = back_up->backing();
  if (const auto* shielded = find_layer<ShieldedAgent>(*s.agent)) {
    out.shield_intervened = shielded->last_intervened();
  }
  if (const auto ex = s.agent->explanation()) {
    out.explanation_names = ex->names;
    out.explanation = ex->values;
  }
  return out;
}

}  // namespace hrlnav::ros_bridge

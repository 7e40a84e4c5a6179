#include "hrlnav/planning/route_guide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hrlnav {

LayerReport route_guide_report(const RouteGuideConfig& config, int replans) {
  return {"route_guide",
          "+route",
          {{"lookahead_m", config.lookahead_m}, {"replan_distance_m", config.replan_distance_m}},
          {{"route_replans", "replans_per_episode", false, replans}}};
}

void validate(const RouteGuideConfig& config) {
  const auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("route guide: ") + field + " must be a positive number of metres");
    }
  };
  positive(config.inflation_m, "inflation_m");
  positive(config.lookahead_m, "lookahead_m");
  positive(config.replan_distance_m, "replan_distance_m");
  if (!(config.near_wall_weight >= 1.0) || !std::isfinite(config.near_wall_weight)) {
    throw std::invalid_argument("route guide: near_wall_weight must be a number >= 1");
  }
  if (!(config.snap_radius_m >= 0.0) || !std::isfinite(config.snap_radius_m)) {
    throw std::invalid_argument("route guide: snap_radius_m must be >= 0 m");
  }
  if (!(config.clearance_m >= 0.0) || !std::isfinite(config.clearance_m)) {
    throw std::invalid_argument("route guide: clearance_m must be >= 0 m");
  }
}

namespace {

CostMapConfig inflated(const RouteGuideConfig& config, double factor) { return {0.25, factor * config.inflation_m}; }

const RouteGuideConfig& validated(const RouteGuideConfig& config) {
  validate(config);
  return config;
}

}  // namespace

RouteGuide::RouteGuide(const OccupancyGrid& map, const RouteGuideConfig& config)
    : config_(validated(config)),
      wide_(map, inflated(config_, 1.0)),
      narrow_(map, inflated(config_, 0.5)),
      wide_planner_(wide_, Connectivity::kEight),
      narrow_planner_(narrow_, Connectivity::kEight) {
  // Rising from 1 at the full inflation to near_wall_weight at half of it, so that
  // a route through a door keeps to its middle.
  std::vector<float> weights(narrow_.geometry().size(), 1.0F);
  const double full = config_.inflation_m;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double c = narrow_.clearance(narrow_.geometry().cell_of(static_cast<std::uint32_t>(i)));
    const double depth = std::clamp((full - c) / (0.5 * full), 0.0, 1.0);
    weights[i] = static_cast<float>(1.0 + (config_.near_wall_weight - 1.0) * depth);
  }
  narrow_planner_.set_cell_weights(std::move(weights));
}

bool RouteGuide::reset(Vec2 start, Vec2 goal) {
  goal_ = goal;
  replans_ = 0;
  failed_replans_ = 0;
  route_.clear();
  arc_.clear();
  progress_ = 0;
  return plan_from(start);
}

Vec2 RouteGuide::snap_to_free(const CostMap& map, Vec2 p) const {
  const GridGeometry& g = map.geometry();
  const CellIndex c = g.world_to_cell(p);
  if (!map.is_blocked(c)) return p;
  // Rings of growing radius; within a ring the nearest free cell centre wins.
  const int max_r = static_cast<int>(std::ceil(config_.snap_radius_m / g.resolution));
  for (int r = 1; r <= max_r; ++r) {
    double best = std::numeric_limits<double>::infinity();
    Vec2 best_p = p;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::abs(dx) != r && std::abs(dy) != r) continue;
        const CellIndex n{c.x + dx, c.y + dy};
        if (map.is_blocked(n)) continue;
        const Vec2 q = g.cell_center(n);
        const double d = distance(p, q);
        if (d < best && d <= config_.snap_radius_m) {
          best = d;
          best_p = q;
        }
      }
    }
    if (std::isfinite(best)) return best_p;
  }
  return p;
}

double RouteGuide::clearance_at(Vec2 p) const {
  const CellIndex c = wide_.geometry().world_to_cell(p);
  return wide_.geometry().contains(c) ? wide_.clearance(c) : 0.0;
}

bool RouteGuide::clear_line(Vec2 a, Vec2 b, double clearance) const {
  const GridGeometry& g = wide_.geometry();
  const double step = 0.5 * g.resolution;
  const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
  for (int k = 0; k <= n; ++k) {
    const CellIndex c = g.world_to_cell(a + (b - a) * (static_cast<double>(k) / n));
    if (!g.contains(c) || wide_.clearance(c) < clearance) return false;
  }
  return true;
}

bool RouteGuide::plan_from(Vec2 start) {
  // Clear of walls if possible; through narrow doors if that is the only way.
  auto path = wide_planner_.plan(snap_to_free(wide_, start), snap_to_free(wide_, goal_));
  GridPlanner* planner = &wide_planner_;
  if (!path) {
    path = narrow_planner_.plan(snap_to_free(narrow_, start), snap_to_free(narrow_, goal_));
    planner = &narrow_planner_;
  }
  if (!path) return false;  // the previous route (if any) stays
  route_ = planner->to_world(*path);
  // The route ends at the goal itself, not at the centre of its (possibly snapped) cell.
  route_.back() = goal_;
  arc_.resize(route_.size());
  arc_[0] = 0.0;
  for (std::size_t i = 1; i < route_.size(); ++i) arc_[i] = arc_[i - 1] + distance(route_[i - 1], route_[i]);
  progress_ = 0;
  return true;
}

Vec2 RouteGuide::target(Vec2 position) {
  if (route_.empty()) return goal_;
  // Advance the route point nearest the robot, searching a window ahead: the
  // robot moves < 1 m per step, and a monotone index never snaps back to an
  // earlier leg of a route that doubles back past it.
  const double window_m = config_.lookahead_m + 2.0 * config_.replan_distance_m;
  std::size_t best = progress_;
  double best_d = distance(position, route_[progress_]);
  for (std::size_t i = progress_ + 1; i < route_.size() && arc_[i] - arc_[progress_] <= window_m; ++i) {
    const double d = distance(position, route_[i]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (best_d <= config_.replan_distance_m) {
    progress_ = best;
  } else if (plan_from(position)) {  // pushed off the route: a new one from here
    ++replans_;
  } else {
    // No route leads on from here (say, a crowd pushed the robot into a spot the
    // inflated map closes off): head back to the old route where the robot left
    // it, and try again on the next call.
    ++failed_replans_;
  }
  // The farthest route point within the lookahead that the robot sees along a
  // clear line; near walls the clearance asked for is the robot's own.
  const double here = clearance_at(position);
  const double limit = arc_[progress_] + config_.lookahead_m;
  std::size_t carrot = std::min(progress_ + 1, route_.size() - 1);
  for (std::size_t i = progress_ + 1; i < route_.size() && arc_[i] <= limit; ++i) {
    const double clearance = std::min({config_.clearance_m, here, clearance_at(route_[i])});
    if (!clear_line(position, route_[i], clearance)) break;
    carrot = i;
  }
  return route_[carrot];
}

}  // namespace hrlnav

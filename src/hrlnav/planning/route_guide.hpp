#pragma once
// A global route for a local policy: A* on a cost map of the static map from the
// robot to the goal, and a "carrot" — a route point up to a fixed arc length ahead
// of the robot — that stands in for the goal the policy sees. This is how a local planner
// is deployed with a map (a global planner feeding it waypoints); the paper
// evaluates without one (PAPER.md §7), so it is an option, off by default.
#include <cstddef>
#include <vector>

#include "hrlnav/core/layer_report.hpp"
#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/map/cost_map.hpp"
#include "hrlnav/map/grid_planner.hpp"

namespace hrlnav {

struct RouteGuideConfig {
  /// Obstacles are inflated by this for planning (about the footprint's corner
  /// radius: routes keep the robot clear of walls); where that closes every way
  /// (a narrow door), by half of it.
  double inflation_m = 1.0;
  /// On such a route a cell costs up to this many times its length the closer it is to
  /// an obstacle (1 at inflation_m, this at half of it): the route squeezes through the
  /// door's middle and keeps the full clearance everywhere else it can (at 1 it would
  /// hug every wall at half of it).
  double near_wall_weight = 10.0;
  double lookahead_m = 3.0;        ///< arc length from the robot's route point to the carrot
  double replan_distance_m = 1.5;  ///< replan when the robot is farther than this from the route
  double snap_radius_m = 2.0;      ///< how far to look for a free cell when an end lies in the inflation
  /// The straight line to the carrot must keep this far from obstacles (or as far as
  /// the robot and the carrot are, if less): the carrot never lies round a corner.
  double clearance_m = 1.0;
};

/// Throws std::invalid_argument naming the field if a value is out of range.
void validate(const RouteGuideConfig& config);

/// A route guide with `config` as a deployment layer in results, having replanned `replans` times.
LayerReport route_guide_report(const RouteGuideConfig& config, int replans = 0);

class RouteGuide {
 public:
  /// Plans on `map` (its cost maps are built here, at 0.25 m; no reference to `map` is kept).
  explicit RouteGuide(const OccupancyGrid& map, const RouteGuideConfig& config = {});
  RouteGuide(const RouteGuide&) = delete;  // the planners point into this object
  RouteGuide& operator=(const RouteGuide&) = delete;

  /// Plans a new route from `start` to `goal`. False if there is none (the carrot is then the goal).
  bool reset(Vec2 start, Vec2 goal);
  /// The point the local policy should head for from `position`: the farthest
  /// route point within the lookahead that is in clear line of sight (the goal
  /// itself near the end; the goal if reset() found no route). Replans from
  /// `position` when the robot has left the route; while that fails, it keeps
  /// the old route and tries again on every call.
  Vec2 target(Vec2 position);

  bool has_route() const noexcept { return !route_.empty(); }
  const std::vector<Vec2>& route() const noexcept { return route_; }
  int replans() const noexcept { return replans_; }  ///< successful replans since reset()
  int failed_replans() const noexcept { return failed_replans_; }
  /// As a deployment layer in results: its settings and replans since reset().
  LayerReport report() const { return route_guide_report(config_, replans_); }

 private:
  bool plan_from(Vec2 start);
  /// The nearest unblocked cost-map cell centre within the snap radius, or `p` if
  /// `p` is free or none is.
  Vec2 snap_to_free(const CostMap& map, Vec2 p) const;
  double clearance_at(Vec2 p) const;
  /// True if the segment keeps at least `clearance` from obstacles.
  bool clear_line(Vec2 a, Vec2 b, double clearance) const;

  RouteGuideConfig config_;
  CostMap wide_;    ///< inflated by inflation_m
  CostMap narrow_;  ///< by half of it
  GridPlanner wide_planner_;
  GridPlanner narrow_planner_;
  Vec2 goal_;
  std::vector<Vec2> route_;
  std::vector<double> arc_;   ///< cumulative arc length along route_
  std::size_t progress_ = 0;  ///< index of the route point nearest the robot (never moves back)
  int replans_ = 0;
  int failed_replans_ = 0;
};

}  // namespace hrlnav

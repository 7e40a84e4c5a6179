#pragma once
// A* on a cost map, 4- or 8-connected, with scratch buffers reused between queries
// (start/goal sampling runs many searches per episode).
#include <cstdint>
#include <optional>
#include <vector>

#include "hrlnav/map/cost_map.hpp"

namespace hrlnav {

enum class Connectivity { kFour, kEight };

struct GridPath {
  std::vector<CellIndex> cells;  ///< start to goal, inclusive
  double length_m = 0.0;         ///< along the cell centres (unweighted)
};

class GridPlanner {
 public:
  explicit GridPlanner(const CostMap& cost_map, Connectivity connectivity = Connectivity::kFour);

  /// Makes entering cell i cost `weights[i]` times its length (each weight >= 1, one
  /// per cell of the cost map; empty: every cell costs its length). Plans then find the
  /// cheapest path, e.g. one that keeps out of a band along the walls where it can.
  /// Throws std::invalid_argument if the size or a weight is wrong.
  void set_cell_weights(std::vector<float> weights);

  /// Shortest path between two free cells, or nullopt if none exists (or an end is blocked).
  std::optional<GridPath> plan(CellIndex start, CellIndex goal);
  /// Same, between world points.
  std::optional<GridPath> plan(Vec2 start, Vec2 goal);

  /// True if this planner searches `map` as it is now (same object and size), so it
  /// can be reused for it instead of allocating a new one.
  bool serves(const CostMap& map) const noexcept { return map_ == &map && g_.size() == map.geometry().size(); }

  /// World positions of a path's cell centres.
  std::vector<Vec2> to_world(const GridPath& path) const;

 private:
  const CostMap* map_;
  Connectivity connectivity_;
  std::vector<float> weights_;  ///< per cell, >= 1; empty: all 1
  std::vector<double> g_;       ///< double: float sums of sqrt(2) steps drift past the stale-entry tolerance
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> visit_;  ///< generation stamp: avoids clearing g_ per query
  std::uint32_t generation_ = 0;
};

/// Points every `spacing` metres of arc length along `path`, ending with its last point.
std::vector<Vec2> extract_waypoints(const std::vector<Vec2>& path, double spacing);

/// Length of a polyline.
double polyline_length(const std::vector<Vec2>& path);

}  // namespace hrlnav

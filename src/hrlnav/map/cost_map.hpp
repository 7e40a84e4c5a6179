#pragma once
// The planning cost map: a coarse grid (0.25 m by default) whose cells are blocked
// when an obstacle lies within the inflation radius. Used to sample start/goal
// positions and to plan A* routes for the robot and pedestrians.
#include <cstdint>
#include <vector>

#include "hrlnav/core/random.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

struct CostMapConfig {
  double resolution = 0.25;       ///< metres per cost cell
  double inflation_radius = 1.0;  ///< cells closer than this to an obstacle are blocked
};

class CostMap {
 public:
  CostMap() = default;
  CostMap(const OccupancyGrid& grid, const CostMapConfig& config);

  const GridGeometry& geometry() const noexcept { return geometry_; }
  bool is_blocked(CellIndex c) const noexcept { return !geometry_.contains(c) || blocked_[geometry_.index(c)] != 0; }
  bool is_free(Vec2 p) const noexcept { return !is_blocked(geometry_.world_to_cell(p)); }
  /// True for cells holding an obstacle (before inflation).
  bool is_obstacle(CellIndex c) const noexcept {
    return geometry_.contains(c) && clearance_[geometry_.index(c)] == 0.0F;
  }
  /// Distance (m) from a cell's centre to the centre of the nearest obstacle cell.
  float clearance(CellIndex c) const noexcept { return clearance_[geometry_.index(c)]; }
  const std::vector<std::uint8_t>& blocked() const noexcept { return blocked_; }
  const std::vector<std::uint32_t>& free_cells() const noexcept { return free_cells_; }
  /// A uniformly random point in a uniformly random free cell. Needs free cells.
  Vec2 random_free_point(Rng& rng) const;

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> blocked_;
  std::vector<float> clearance_;
  std::vector<std::uint32_t> free_cells_;  ///< indices of unblocked cells, for sampling
};

}  // namespace hrlnav

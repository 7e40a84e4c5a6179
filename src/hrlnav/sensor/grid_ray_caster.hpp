#pragma once
// Ray casting against an occupancy grid, exact to the cell boundary: the returned
// distance is where the ray enters the first obstacle cell.
//
// Speed comes from empty-space skipping: a chessboard distance field over 2x2-cell
// tiles gives, for every tile, a square of free tiles around it. Rays jump to the
// exit of that square through open space and fall back to an exact cell-by-cell
// traversal (Amanatides & Woo) only next to obstacles.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

class GridRayCaster {
 public:
  explicit GridRayCaster(std::shared_ptr<const OccupancyGrid> grid);

  /// Distance along unit `dir` from `origin` to the first obstacle cell, or
  /// `max_range` if there is none within it. Space outside the grid is free.
  /// NaN for a non-finite origin or direction. Every ray takes at most
  /// width + height traversal steps, whatever its origin and direction.
  double cast(Vec2 origin, Vec2 dir, double max_range) const noexcept;

  /// The same for many rays from one origin (a scan): ranges[i] for dirs[i].
  void cast_many(Vec2 origin, std::span<const Vec2> dirs, double max_range, std::span<double> ranges) const noexcept;

  const OccupancyGrid& grid() const noexcept { return *grid_; }
  const std::shared_ptr<const OccupancyGrid>& grid_ptr() const noexcept { return grid_; }

  static constexpr int kTileShift = 1;  ///< tiles of 2 x 2 cells

 private:
  std::shared_ptr<const OccupancyGrid> grid_;
  /// Per tile: chessboard distance k (in tiles) to the nearest tile holding an
  /// obstacle; tiles within k-1 of this one are free. 0 for obstacle and rim tiles.
  std::vector<std::uint8_t> margin_;
  int tiles_wide_ = 0;
  int tiles_high_ = 0;
};

}  // namespace hrlnav

#pragma once
// The occupancy grid: one signed byte per cell with ROS nav_msgs/OccupancyGrid
// semantics (-1 unknown, 0 free, 100 occupied, values between from "scale" maps).
#include <cstdint>
#include <vector>

#include "hrlnav/map/grid_geometry.hpp"

namespace hrlnav {

class OccupancyGrid {
 public:
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;

  OccupancyGrid() = default;
  /// A grid of the given geometry with every cell set to `fill`.
  explicit OccupancyGrid(const GridGeometry& geometry, std::int8_t fill = kFree);

  const GridGeometry& geometry() const noexcept { return geometry_; }
  int width() const noexcept { return geometry_.width; }
  int height() const noexcept { return geometry_.height; }
  double resolution() const noexcept { return geometry_.resolution; }
  Vec2 origin() const noexcept { return geometry_.origin; }

  std::int8_t at(CellIndex c) const noexcept { return cells_[geometry_.index(c)]; }
  void set(CellIndex c, std::int8_t v) noexcept { cells_[geometry_.index(c)] = v; }
  /// An obstacle for the simulator: only cells marked fully occupied. (Unknown cells
  /// become obstacles at load time when the loader is asked to.)
  bool is_obstacle(CellIndex c) const noexcept { return at(c) == kOccupied; }
  /// Obstacle test for world points; points outside the grid count as free.
  bool is_obstacle(Vec2 p) const noexcept {
    const CellIndex c = geometry_.world_to_cell(p);
    return geometry_.contains(c) && is_obstacle(c);
  }

  const std::vector<std::int8_t>& cells() const noexcept { return cells_; }
  std::vector<std::int8_t>& cells() noexcept { return cells_; }
  /// Fills the axis-aligned cell range [x0, x1] x [y0, y1] (clipped to the grid).
  void fill_rect(CellIndex lo, CellIndex hi, std::int8_t v) noexcept;

  /// Changes where the grid lies in the world without touching its cells.
  void set_origin(Vec2 origin) noexcept { geometry_.origin = origin; }
  void set_resolution(double resolution) noexcept { geometry_.resolution = resolution; }

  struct Counts {
    std::size_t free = 0;
    std::size_t occupied = 0;
    std::size_t unknown = 0;
    std::size_t intermediate = 0;  ///< values strictly between free and occupied
  };
  Counts counts() const noexcept;

 private:
  GridGeometry geometry_;
  std::vector<std::int8_t> cells_;
};

}  // namespace hrlnav

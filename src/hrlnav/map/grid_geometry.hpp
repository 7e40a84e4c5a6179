#pragma once
// Where a grid lies in the world: size in cells, resolution, and the world position
// of the lower-left corner of cell (0, 0). Row 0 is the bottom row (ROS convention).
#include <cmath>
#include <cstddef>

#include "hrlnav/geometry/pose.hpp"

namespace hrlnav {

struct CellIndex {
  int x = 0;
  int y = 0;
  constexpr bool operator==(const CellIndex&) const noexcept = default;
};

struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 1.0;  ///< metres per cell
  Vec2 origin;              ///< world position of the lower-left corner of cell (0, 0)

  std::size_t size() const noexcept { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  double width_m() const noexcept { return width * resolution; }
  double height_m() const noexcept { return height * resolution; }
  bool contains(CellIndex c) const noexcept { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  std::size_t index(CellIndex c) const noexcept {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.x);
  }
  CellIndex cell_of(std::size_t i) const noexcept {
    return {static_cast<int>(i % static_cast<std::size_t>(width)),
            static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  /// The cell containing world point p (may be outside the grid; a point too far away to
  /// index, or NaN, gives a cell outside every grid rather than an int overflow).
  CellIndex world_to_cell(Vec2 p) const noexcept {
    return {cell_coordinate((p.x - origin.x) / resolution), cell_coordinate((p.y - origin.y) / resolution)};
  }
  static int cell_coordinate(double cells) noexcept {
    constexpr double kFar = 1 << 30;
    if (!(cells > -kFar)) return -(1 << 30);  // also NaN
    if (cells > kFar) return 1 << 30;
    return static_cast<int>(std::floor(cells));
  }
  Vec2 cell_center(CellIndex c) const noexcept {
    return {origin.x + (c.x + 0.5) * resolution, origin.y + (c.y + 0.5) * resolution};
  }
};

}  // namespace hrlnav

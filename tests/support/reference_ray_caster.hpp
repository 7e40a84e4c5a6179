#pragma once
// Reference ray casters for testing GridRayCaster: slow, simple, independent of its
// empty-space skipping.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav::testing {

/// The nearest entry of the ray into any obstacle cell's square, over every cell.
inline double brute_force_cast(const OccupancyGrid& g, Vec2 o, Vec2 d, double max_range) {
  double best = max_range;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (!g.is_obstacle(CellIndex{x, y})) continue;
      const double r = g.resolution();
      const OrientedBox cell{{g.origin().x + x * r, g.origin().y + y * r, 0.0}, {0.0, r, 0.0, r}};
      best = std::min(best, ray_intersect(o, d, cell));
    }
  }
  return best;
}

/// The textbook cell-by-cell traversal (Amanatides & Woo), for origins inside the
/// grid: cell (i, j) spans [i, i+1) x [j, j+1) in cell units, and where the ray
/// crosses a corner exactly it steps in y first. Space outside the grid is free.
/// Direction components below 1e-300 (whose reciprocal overflows) count as zero.
inline double textbook_cast(const OccupancyGrid& g, Vec2 o, Vec2 d, double max_range) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (std::abs(d.x) < 1e-300) d.x = 0.0;
  if (std::abs(d.y) < 1e-300) d.y = 0.0;
  const double inv_res = 1.0 / g.resolution();
  const double px = (o.x - g.origin().x) * inv_res;
  const double py = (o.y - g.origin().y) * inv_res;
  const double t_max = max_range * inv_res;
  auto ix = static_cast<int>(std::floor(px));
  auto iy = static_cast<int>(std::floor(py));
  const int sx = d.x >= 0.0 ? 1 : -1;
  const int sy = d.y >= 0.0 ? 1 : -1;
  const double inv_dx = d.x != 0.0 ? 1.0 / d.x : kInf;
  const double inv_dy = d.y != 0.0 ? 1.0 / d.y : kInf;
  double t = 0.0;
  while (t < t_max && ix >= 0 && iy >= 0 && ix < g.width() && iy < g.height()) {
    if (g.at(CellIndex{ix, iy}) == OccupancyGrid::kOccupied) return t * g.resolution();
    const double cx = ((sx > 0 ? ix + 1 : ix) - px) * inv_dx;
    const double cy = ((sy > 0 ? iy + 1 : iy) - py) * inv_dy;
    if (cx < cy) {
      t = cx;
      ix += sx;
    } else {
      t = cy;
      iy += sy;
    }
  }
  return max_range;
}

}  // namespace hrlnav::testing

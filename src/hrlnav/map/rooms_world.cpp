#include "hrlnav/map/rooms_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hrlnav {

namespace {

struct Region {
  double x0, y0, x1, y1;  // free interior, metres
};

/// A door on a wall: the interval [lo, hi] along the wall's direction.
struct Door {
  bool vertical_wall;  // the wall runs along y at x = at
  double at, lo, hi;
};

class Divider {
 public:
  Divider(const RoomsWorldConfig& c, Rng& rng, OccupancyGrid& grid) : c_(c), rng_(rng), grid_(grid) {}

  void divide(const Region& r) {
    const double w = r.x1 - r.x0;
    const double h = r.y1 - r.y0;
    const bool can_x = w >= 2.0 * c_.min_room + c_.wall_thickness;  // a wall across x (vertical)
    const bool can_y = h >= 2.0 * c_.min_room + c_.wall_thickness;
    if ((w <= c_.max_room && h <= c_.max_room) || (!can_x && !can_y)) {
      furnish(r);
      return;
    }
    const bool vertical = can_x && (!can_y || (w > h) || (w == h && rng_.bernoulli(0.5)));
    const double lo = (vertical ? r.x0 : r.y0) + c_.min_room;
    const double hi = (vertical ? r.x1 : r.y1) - c_.min_room - c_.wall_thickness;
    // A wall must not end in one of the doors of the walls it meets.
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double at = rng_.uniform(lo, hi);
      if (blocks_a_door(vertical, at, r)) continue;
      const double span_lo = vertical ? r.y0 : r.x0;
      const double span_hi = vertical ? r.y1 : r.x1;
      const double width = rng_.uniform(c_.min_door, std::min(c_.max_door, span_hi - span_lo - 2.0 * c_.door_margin));
      const double start = rng_.uniform(span_lo + c_.door_margin, span_hi - c_.door_margin - width);
      build_wall(vertical, at, span_lo, span_hi, start, start + width);
      doors_.push_back({vertical, at, start, start + width});
      if (vertical) {
        divide({r.x0, r.y0, at, r.y1});
        divide({at + c_.wall_thickness, r.y0, r.x1, r.y1});
      } else {
        divide({r.x0, r.y0, r.x1, at});
        divide({r.x0, at + c_.wall_thickness, r.x1, r.y1});
      }
      return;
    }
    furnish(r);  // no wall fits between the doors: one large room
  }

 private:
  /// True if a wall at `at` across region r would run into a door of a perpendicular wall.
  bool blocks_a_door(bool vertical, double at, const Region& r) const {
    for (const Door& d : doors_) {
      if (d.vertical_wall == vertical) continue;  // parallel walls never meet
      const double near = vertical ? r.y0 - c_.wall_thickness : r.x0 - c_.wall_thickness;
      const double far = vertical ? r.y1 : r.x1;
      if (std::abs(d.at - near) > 1e-6 && std::abs(d.at - far) > 1e-6) continue;  // not a wall of this region
      if (at + c_.wall_thickness > d.lo - c_.door_margin && at < d.hi + c_.door_margin) return true;
    }
    return false;
  }

  void build_wall(bool vertical, double at, double lo, double hi, double door_lo, double door_hi) {
    const auto fill = [&](double a0, double a1) {
      if (a1 <= a0) return;
      if (vertical)
        fill_metres(at, a0, at + c_.wall_thickness, a1);
      else
        fill_metres(a0, at, a1, at + c_.wall_thickness);
    };
    fill(lo, door_lo);
    fill(door_hi, hi);
  }

  void furnish(const Region& r) {
    if (!rng_.bernoulli(c_.furniture_probability)) return;
    const double w = r.x1 - r.x0;
    const double h = r.y1 - r.y0;
    // A desk of 0.6-1.6 m by 0.6-1.0 m, with at least 1.5 m free on every side.
    const double dw = rng_.uniform(0.6, 1.6);
    const double dh = rng_.uniform(0.6, 1.0);
    if (w < dw + 3.0 || h < dh + 3.0) return;
    const double x = rng_.uniform(r.x0 + 1.5, r.x1 - 1.5 - dw);
    const double y = rng_.uniform(r.y0 + 1.5, r.y1 - 1.5 - dh);
    fill_metres(x, y, x + dw, y + dh);
  }

  void fill_metres(double x0, double y0, double x1, double y1) {
    const double res = grid_.resolution();
    const auto cell = [&](double v) { return static_cast<int>(std::floor(v / res + 1e-9)); };
    grid_.fill_rect({cell(x0), cell(y0)}, {cell(x1) - 1, cell(y1) - 1}, OccupancyGrid::kOccupied);
  }

  const RoomsWorldConfig& c_;
  Rng& rng_;
  OccupancyGrid& grid_;
  std::vector<Door> doors_;
};

}  // namespace

OccupancyGrid generate_rooms_world(const RoomsWorldConfig& c, Rng& rng) {
  if (!(c.resolution > 0.0) || !(c.wall_thickness > 0.0) || !(c.min_room > 0.0) || c.max_room < c.min_room ||
      !(c.min_door > 0.0) || c.max_door < c.min_door || c.door_margin < 0.0 ||
      c.min_door + 2.0 * c.door_margin > c.min_room || c.size < c.min_room + 2.0 * c.wall_thickness ||
      c.furniture_probability < 0.0 || c.furniture_probability > 1.0) {
    throw std::invalid_argument("RoomsWorldConfig: inconsistent parameters");
  }
  GridGeometry g;
  g.width = g.height = static_cast<int>(std::lround(c.size / c.resolution));
  g.resolution = c.resolution;
  OccupancyGrid grid(g, OccupancyGrid::kOccupied);
  const auto border = static_cast<int>(std::lround(c.wall_thickness / c.resolution));
  grid.fill_rect({border, border}, {g.width - 1 - border, g.height - 1 - border}, OccupancyGrid::kFree);
  const double inner = border * c.resolution;
  Divider(c, rng, grid).divide({inner, inner, c.size - inner, c.size - inner});
  return grid;
}

}  // namespace hrlnav

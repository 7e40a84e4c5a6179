#include "hrlnav/sensor/grid_ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace hrlnav {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kTile = 1 << GridRayCaster::kTileShift;
}  // namespace

GridRayCaster::GridRayCaster(std::shared_ptr<const OccupancyGrid> grid) : grid_(std::move(grid)) {
  if (!grid_) throw std::invalid_argument("GridRayCaster: null grid");
  const int w = grid_->width();
  const int h = grid_->height();
  tiles_wide_ = (w + kTile - 1) >> kTileShift;
  tiles_high_ = (h + kTile - 1) >> kTileShift;
  const auto tw = static_cast<std::size_t>(tiles_wide_);
  // Chessboard distance, in tiles, from each tile to the nearest tile holding an
  // obstacle. Tiles on the grid's rim count as obstacles so that jumps never leave
  // the grid (the exact traversal handles rays that exit).
  std::vector<std::uint8_t> dist(tw * static_cast<std::size_t>(tiles_high_), 0);
  const auto& cells = grid_->cells();
  for (int y = 0; y < h; ++y) {
    const std::int8_t* row = cells.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    std::uint8_t* trow = dist.data() + static_cast<std::size_t>(y >> kTileShift) * tw;
    for (int x = 0; x < w; ++x) trow[x >> kTileShift] |= row[x] == OccupancyGrid::kOccupied ? 1 : 0;
  }
  constexpr std::uint8_t kFar = 255;
  for (int ty = 0; ty < tiles_high_; ++ty) {
    for (int tx = 0; tx < tiles_wide_; ++tx) {
      std::uint8_t& d = dist[static_cast<std::size_t>(ty) * tw + static_cast<std::size_t>(tx)];
      const bool rim = tx == 0 || ty == 0 || tx == tiles_wide_ - 1 || ty == tiles_high_ - 1;
      d = (d != 0 || rim) ? 0 : kFar;
    }
  }
  // Two-pass chamfer with unit weights on the 8-neighbourhood = exact chessboard distance.
  const auto at = [&](int x, int y) -> std::uint8_t& {
    return dist[static_cast<std::size_t>(y) * tw + static_cast<std::size_t>(x)];
  };
  const auto relax = [](std::uint8_t& d, std::uint8_t n) {
    if (n + 1 < d) d = static_cast<std::uint8_t>(n + 1);
  };
  for (int y = 1; y < tiles_high_; ++y) {
    for (int x = 1; x < tiles_wide_ - 1; ++x) {
      std::uint8_t& d = at(x, y);
      relax(d, at(x - 1, y));
      relax(d, at(x - 1, y - 1));
      relax(d, at(x, y - 1));
      relax(d, at(x + 1, y - 1));
    }
  }
  for (int y = tiles_high_ - 2; y >= 0; --y) {
    for (int x = tiles_wide_ - 2; x >= 1; --x) {
      std::uint8_t& d = at(x, y);
      relax(d, at(x + 1, y));
      relax(d, at(x + 1, y + 1));
      relax(d, at(x, y + 1));
      relax(d, at(x - 1, y + 1));
    }
  }
  // Chessboard distance k >= 1 means the tiles within distance k-1 are all free.
  margin_ = std::move(dist);
}

namespace {

/// One ray in flight, in cell units: cell (i, j) spans [i, i+1) x [j, j+1).
///
/// Termination by construction: every advance moves (ix, iy) at least one cell in
/// the ray's direction of travel on one axis and never backwards on either, so a
/// ray that stays in the grid takes at most width + height advances. cast_many
/// enforces that bound for the scan as a whole; reaching it means the invariant broke.
struct RayState {
  double px, py, dx, dy, inv_dx, inv_dy, t, t_max;
  double t_base;  ///< where the ray was restarted at the grid's edge (origins outside it)
  /// A bound on the rounding error of a position p + t d along the ray (cells).
  double rounding;
  int ix, iy, sx, sy;
};

#if !defined(NDEBUG) || defined(HRLNAV_CHECK_INVARIANTS)
/// Called when a scan exhausts its step bound: a bug in the traversal, never input.
[[noreturn, gnu::cold]] void step_bound_violated(const RayState& r) {
  std::fprintf(stderr,
               "GridRayCaster: scan exceeded its step bound; a ray in flight: origin %.17g, %.17g cells, direction "
               "%.17g, %.17g, t %.17g, cell %d, %d\n",
               r.px, r.py, r.dx, r.dy, r.t, r.ix, r.iy);
  std::abort();
}
#endif

/// The cell on one axis that the ray is in at time `t`, between `from` (its cell
/// before the jump) and `edge` (the free square's last cell on that axis), moving
/// by `s`: counted off the boundary crossing times (b - p) / d, the same times the
/// exact traversal compares. Where both axes cross at once the exact traversal
/// steps y first, so an x crossing at `t` counts only when the ray leaves the
/// square by x (`crossing_at_t_counts`) and a y crossing at `t` always counts.
/// Used where the position p + t d lies within rounding of a grid line (rays that
/// graze a cell corner or run along a grid line).
inline int exact_cell_at(double p, double inv_d, int s, double t, int from, int edge, bool crossing_at_t_counts,
                         int estimate) {
  int j = s > 0 ? std::clamp(estimate, from, edge) : std::clamp(estimate, edge, from);
  const auto crossed = [&](int boundary) {
    const double tb = (boundary - p) * inv_d;
    return crossing_at_t_counts ? tb <= t : tb < t;
  };
  // Cell j is entered through boundary j (moving up) or j + 1 (moving down).
  const int entry = s > 0 ? 0 : 1;
  while (j != from && !crossed(j + entry)) j -= s;
  while (j != edge && crossed(j + s + entry)) j += s;
  return j;
}

/// What every ray of a scan shares: its origin in cell units, its range in cells.
struct ScanStart {
  double px, py, t_max;
  bool finite;    ///< the origin is finite (else every range is NaN)
  bool in_reach;  ///< the origin's cell coordinates did not overflow and the range is positive

  ScanStart(const GridGeometry& g, Vec2 origin, double max_range) {
    const double inv_res = 1.0 / g.resolution;
    px = (origin.x - g.origin.x) * inv_res;
    py = (origin.y - g.origin.y) * inv_res;
    t_max = max_range * inv_res;
    finite = std::isfinite(origin.x) && std::isfinite(origin.y);
    in_reach = std::isfinite(px) && std::isfinite(py) && t_max > 0.0;  // a far origin's cells overflow
  }
};

}  // namespace

/// Sets up `r`; returns false (and the range in `result`) if the ray never enters the grid.
static bool start_ray(RayState& r, const GridGeometry& g, const ScanStart& start, Vec2 dir, double max_range,
                      double& result) {
  if (!start.finite || !std::isfinite(dir.x) || !std::isfinite(dir.y)) [[unlikely]] {
    result = std::numeric_limits<double>::quiet_NaN();  // no range exists; let the caller see it
    return false;
  }
  if (!start.in_reach) [[unlikely]] {
    result = max_range;
    return false;
  }
  const int w = g.width;
  const int h = g.height;
  r.px = start.px;
  r.py = start.py;
  r.t_max = start.t_max;
  // Components too small to invert (their reciprocal overflows) are zero: such a
  // ray deviates from the axis by less than 1e-300 rad.
  r.dx = std::abs(dir.x) < 1e-300 ? 0.0 : dir.x;
  r.dy = std::abs(dir.y) < 1e-300 ? 0.0 : dir.y;
  r.inv_dx = r.dx != 0.0 ? 1.0 / r.dx : kInf;
  r.inv_dy = r.dy != 0.0 ? 1.0 / r.dy : kInf;
  // A zero component steps "forward" with an infinite time to its next boundary.
  r.sx = r.dx >= 0.0 ? 1 : -1;
  r.sy = r.dy >= 0.0 ? 1 : -1;
  r.t = 0.0;
  r.t_base = 0.0;
  if (r.px < 0.0 || r.py < 0.0 || r.px >= w || r.py >= h) {
    // Origin outside the grid: advance to where the ray enters it, if it does.
    double t0 = 0.0;
    double t1 = r.t_max;
    const double o[2] = {r.px, r.py};
    const double inv[2] = {r.inv_dx, r.inv_dy};
    const double hi[2] = {static_cast<double>(w), static_cast<double>(h)};
    for (int a = 0; a < 2; ++a) {
      if (std::isinf(inv[a])) {
        if (o[a] < 0.0 || o[a] >= hi[a]) {
          result = max_range;
          return false;
        }
        continue;
      }
      double ta = (0.0 - o[a]) * inv[a];
      double tb = (hi[a] - o[a]) * inv[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 >= t1) {
      result = max_range;
      return false;
    }
    // Restart the ray where it enters: positions along it are then computed near the
    // grid, however far away its origin lies.
    r.px += t0 * r.dx;
    r.py += t0 * r.dy;
    r.t_base = t0;
    r.t_max -= t0;
  }
  // Inside the grid coordinates are non-negative, so truncation is floor.
  r.ix = std::clamp(static_cast<int>(r.px), 0, w - 1);
  r.iy = std::clamp(static_cast<int>(r.py), 0, h - 1);
  // p + t d is off by a few ulps of |p| + t, and t stays below w + h inside the
  // grid; 1e-10 of that leaves a wide safety factor.
  r.rounding = 1e-10 * (1.0 + std::abs(r.px) + std::abs(r.py) + w + h);
  return true;
}

/// Advances `r` by one jump or one cell; returns true when it has finished, with
/// the range in cell units in `r.t` (t_max or more for "no hit").
static inline bool advance_ray(RayState& r, const std::int8_t* cells, const std::uint8_t* margin, int w, int h,
                               std::size_t tiles_wide) {
  constexpr int kShift = GridRayCaster::kTileShift;
  const int tx = r.ix >> kShift;
  const int ty = r.iy >> kShift;
  const int k = margin[static_cast<std::size_t>(ty) * tiles_wide + static_cast<std::size_t>(tx)];
  if (k != 0) {
    // A free tile: jump to where the ray leaves the free square of tiles
    // [t-m, t+m]^2 with m = k-1, into the first cell beyond it on the exit axis.
    const int m = k - 1;
    const int xb = (r.sx > 0 ? tx + m + 1 : tx - m) << kShift;
    const int yb = (r.sy > 0 ? ty + m + 1 : ty - m) << kShift;
    const double ex = (xb - r.px) * r.inv_dx;
    const double ey = (yb - r.py) * r.inv_dy;
    // Branch-free: which side the ray leaves by is unpredictable.
    const bool by_x = ex < ey;
    r.t = by_x ? ex : ey;
    if (r.t >= r.t_max) return true;         // also before positions at t = inf (a zero direction)
    const int xin = r.sx > 0 ? xb - 1 : xb;  // the square's last cell column / row
    const int yin = r.sy > 0 ? yb - 1 : yb;
    // The other axis's cell from the position (p + t d), which is exact unless the
    // position lies within rounding of a grid line; then count boundary crossings
    // instead, so that the jump lands where stepping cell by cell would have.
    // (Squares keep off the grid's rim, so the position is positive: truncation is floor.)
    const double q = by_x ? r.py + r.t * r.dy : r.px + r.t * r.dx;
    const int j = static_cast<int>(q - r.rounding);
    if (j != static_cast<int>(q + r.rounding)) [[unlikely]] {
      if (by_x) {
        r.iy = exact_cell_at(r.py, r.inv_dy, r.sy, r.t, r.iy, yin, true, j);
      } else {
        r.ix = exact_cell_at(r.px, r.inv_dx, r.sx, r.t, r.ix, xin, false, j);
      }
      (by_x ? r.ix : r.iy) = by_x ? xin + r.sx : yin + r.sy;
      return false;
    }
    r.ix = by_x ? xin + r.sx : j;
    r.iy = by_x ? j : yin + r.sy;
    return false;
  }
  if (cells[static_cast<std::size_t>(r.iy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(r.ix)] ==
      OccupancyGrid::kOccupied) {
    return true;
  }
  const double cx = ((r.sx > 0 ? r.ix + 1 : r.ix) - r.px) * r.inv_dx;
  const double cy = ((r.sy > 0 ? r.iy + 1 : r.iy) - r.py) * r.inv_dy;
  const bool by_x = cx < cy;
  r.t = by_x ? cx : cy;
  r.ix += by_x ? r.sx : 0;
  r.iy += by_x ? 0 : r.sy;
  if (r.t >= r.t_max) return true;
  if (static_cast<unsigned>(r.ix) >= static_cast<unsigned>(w) ||
      static_cast<unsigned>(r.iy) >= static_cast<unsigned>(h)) {
    r.t = r.t_max;  // left the grid: no return
    return true;
  }
  return false;
}

double GridRayCaster::cast(Vec2 origin, Vec2 dir, double max_range) const noexcept {
  double range = 0.0;
  cast_many(origin, std::span<const Vec2>(&dir, 1), max_range, std::span<double>(&range, 1));
  return range;
}

void GridRayCaster::cast_many(Vec2 origin, std::span<const Vec2> dirs, double max_range,
                              std::span<double> ranges) const noexcept {
  const GridGeometry& g = grid_->geometry();
  const std::int8_t* cells = grid_->cells().data();
  const std::uint8_t* margin = margin_.data();
  const auto tw = static_cast<std::size_t>(tiles_wide_);
  const std::size_t n = std::min(dirs.size(), ranges.size());
  // Several rays in flight at once: their dependency chains interleave, which
  // hides the latency of each jump (each is a load, a multiply and a convert).
  constexpr std::size_t kLanes = 4;
  RayState lane[kLanes];
  std::size_t lane_ray[kLanes];
  std::size_t active = 0;
  std::size_t next = 0;
  const ScanStart start(g, origin, max_range);
  const auto refill = [&](std::size_t k) {
    while (next < n) {
      const std::size_t i = next++;
      if (start_ray(lane[k], g, start, dirs[i], max_range, ranges[i])) {
        lane_ray[k] = i;
        return true;
      }
    }
    return false;
  };
  for (std::size_t k = 0; k < kLanes; ++k) {
    if (!refill(k)) break;
    ++active;
  }
  // The traversal's bound, for the whole scan: no ray takes more than width +
  // height + 2 advances (see RayState).
  const std::size_t per_ray = static_cast<std::size_t>(g.width) + static_cast<std::size_t>(g.height) + 2;
  std::size_t steps_left = per_ray * n;
  while (active > 0) {
    if (steps_left < active) [[unlikely]] {
#if !defined(NDEBUG) || defined(HRLNAV_CHECK_INVARIANTS)
      step_bound_violated(lane[0]);
#endif
      // Release builds end the rays where they are rather than spin.
      for (std::size_t k = 0; k < active; ++k) {
        ranges[lane_ray[k]] = std::min((lane[k].t_base + lane[k].t) * g.resolution, max_range);
      }
      while (next < n) ranges[next++] = max_range;
      return;
    }
    steps_left -= active;
    for (std::size_t k = 0; k < active;) {
      if (!advance_ray(lane[k], cells, margin, g.width, g.height, tw)) {
        ++k;
        continue;
      }
      ranges[lane_ray[k]] = std::min((lane[k].t_base + lane[k].t) * g.resolution, max_range);
      if (!refill(k)) {  // no rays left: move the last active lane here
        --active;
        lane[k] = lane[active];
        lane_ray[k] = lane_ray[active];
      } else {
        ++k;
      }
    }
  }
}

}  // namespace hrlnav

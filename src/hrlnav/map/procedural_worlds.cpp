#include "hrlnav/map/procedural_worlds.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace hrlnav {

namespace {

/// Carves the square of half-width r around every cell of the segment a -> b
/// (axis-aligned) in a coarse row-major grid of 0 = free / 1 = rock.
void carve_segment(std::vector<std::uint8_t>& coarse, int n, CellIndex a, CellIndex b, int r) {
  const int x0 = std::max(std::min(a.x, b.x) - r, 0);
  const int x1 = std::min(std::max(a.x, b.x) + r, n - 1);
  const int y0 = std::max(std::min(a.y, b.y) - r, 0);
  const int y1 = std::min(std::max(a.y, b.y) + r, n - 1);
  for (int y = y0; y <= y1; ++y) {
    std::memset(&coarse[static_cast<std::size_t>(y) * static_cast<std::size_t>(n) + static_cast<std::size_t>(x0)], 0,
                static_cast<std::size_t>(x1 - x0 + 1));
  }
}

}  // namespace

OccupancyGrid generate_indoor_world(const IndoorWorldConfig& c, Rng& rng) {
  if (c.coarse_size < 1 || c.upscale < 1 || c.min_iterations > c.max_iterations ||
      c.min_corridor_radius > c.max_corridor_radius || c.min_corridor_radius < 0 || !(c.resolution > 0.0)) {
    throw std::invalid_argument("IndoorWorldConfig: inconsistent parameters");
  }
  const int n = c.coarse_size;
  std::vector<std::uint8_t> coarse(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 1);
  const auto r = static_cast<int>(rng.uniform_int(c.min_corridor_radius, c.max_corridor_radius));
  const auto iterations = static_cast<int>(rng.uniform_int(c.min_iterations, c.max_iterations));
  const int margin = r + 2;
  if (n - 1 - margin < margin) throw std::invalid_argument("IndoorWorldConfig: map too small for the corridors");

  std::vector<CellIndex> nodes{{n / 2, n / 2}};
  carve_segment(coarse, n, nodes[0], nodes[0], r);
  for (int it = 0; it < iterations; ++it) {
    const CellIndex p{static_cast<int>(rng.uniform_int(margin, n - 1 - margin)),
                      static_cast<int>(rng.uniform_int(margin, n - 1 - margin))};
    const CellIndex* nearest = &nodes[0];
    int best = std::abs(p.x - nearest->x) + std::abs(p.y - nearest->y);
    for (const CellIndex& q : nodes) {
      const int d = std::abs(p.x - q.x) + std::abs(p.y - q.y);
      if (d < best) {
        best = d;
        nearest = &q;
      }
    }
    // L-shaped corridor: first along x then y, or first along y then x.
    const CellIndex corner = rng.bernoulli(0.5) ? CellIndex{p.x, nearest->y} : CellIndex{nearest->x, p.y};
    carve_segment(coarse, n, *nearest, corner, r);
    carve_segment(coarse, n, corner, p, r);
    nodes.push_back(p);
  }

  GridGeometry g;
  g.width = g.height = n * c.upscale;
  g.resolution = c.resolution;
  OccupancyGrid grid(g, OccupancyGrid::kOccupied);
  auto& cells = grid.cells();
  const auto up = static_cast<std::size_t>(c.upscale);
  const auto w = static_cast<std::size_t>(g.width);
  for (int cy = 0; cy < n; ++cy) {
    std::int8_t* first_row = cells.data() + static_cast<std::size_t>(cy) * up * w;
    for (int cx = 0; cx < n; ++cx) {
      const std::int8_t v =
          coarse[static_cast<std::size_t>(cy) * static_cast<std::size_t>(n) + static_cast<std::size_t>(cx)] != 0
              ? OccupancyGrid::kOccupied
              : OccupancyGrid::kFree;
      std::memset(first_row + static_cast<std::size_t>(cx) * up, v, up);
    }
    for (std::size_t k = 1; k < up; ++k) std::memcpy(first_row + k * w, first_row, w);
  }
  return grid;
}

OccupancyGrid generate_outdoor_world(const OutdoorWorldConfig& c, Rng& rng) {
  if (c.size < 1 || c.border < 0 || c.obstacles < 0 || !(c.resolution > 0.0) || c.u_min > c.u_max) {
    throw std::invalid_argument("OutdoorWorldConfig: inconsistent parameters");
  }
  GridGeometry g;
  g.width = g.height = c.size;
  g.resolution = c.resolution;
  OccupancyGrid grid(g, OccupancyGrid::kOccupied);
  grid.fill_rect({c.border, c.border}, {c.size - 1 - c.border, c.size - 1 - c.border}, OccupancyGrid::kFree);
  for (int i = 0; i < c.obstacles; ++i) {
    const auto half = static_cast<int>(c.half_width_scale * rng.uniform(c.u_min, c.u_max));
    const CellIndex centre{static_cast<int>(rng.uniform_int(0, c.size - 1)),
                           static_cast<int>(rng.uniform_int(0, c.size - 1))};
    grid.fill_rect({centre.x - half, centre.y - half}, {centre.x + half, centre.y + half}, OccupancyGrid::kOccupied);
  }
  return grid;
}

}  // namespace hrlnav

#include "hrlnav/sensor/grid_ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "hrlnav/core/random.hpp"
#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/map/procedural_worlds.hpp"

namespace hrlnav {
namespace {

/// Reference: the nearest entry of the ray into any obstacle cell's square.
double brute_force(const OccupancyGrid& g, Vec2 o, Vec2 d, double max_range) {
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

OccupancyGrid random_grid(Rng& rng) {
  const auto w = static_cast<int>(rng.uniform_int(5, 70));
  const auto h = static_cast<int>(rng.uniform_int(5, 70));
  GridGeometry geo{w, h, rng.uniform(0.03, 0.3), {rng.uniform(-5, 5), rng.uniform(-5, 5)}};
  OccupancyGrid g(geo);
  // Blobs and speckle: both long free stretches (jumps) and many boundaries.
  const double density = rng.uniform(0.0, 0.08);
  for (auto& c : g.cells()) c = rng.bernoulli(density) ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  const auto blobs = rng.uniform_int(0, 6);
  for (int b = 0; b < blobs; ++b) {
    const CellIndex lo{static_cast<int>(rng.uniform_int(0, w - 1)), static_cast<int>(rng.uniform_int(0, h - 1))};
    g.fill_rect(lo, {lo.x + static_cast<int>(rng.uniform_int(0, 8)), lo.y + static_cast<int>(rng.uniform_int(0, 8))},
                OccupancyGrid::kOccupied);
  }
  return g;
}

TEST(GridRayCaster, ExactToTheCellBoundaryOnRandomMapsAndPoses) {
  Rng rng(2024);
  int hits = 0;
  int misses = 0;
  for (int trial = 0; trial < 60; ++trial) {
    auto grid = std::make_shared<const OccupancyGrid>(random_grid(rng));
    const GridRayCaster caster(grid);
    const GridGeometry& g = grid->geometry();
    for (int q = 0; q < 40; ++q) {
      // Origins mostly inside, sometimes outside the grid.
      const Vec2 o{g.origin.x + rng.uniform(-0.2, 1.2) * g.width_m(), g.origin.y + rng.uniform(-0.2, 1.2) * g.height_m()};
      double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      if (q % 10 == 0) a = (q / 10) * std::numbers::pi / 2;  // axis-aligned rays too
      const Vec2 d{std::cos(a), std::sin(a)};
      const double max_range = rng.uniform(0.5, 1.5) * g.width_m();
      const double expected = brute_force(*grid, o, d, max_range);
      const double got = caster.cast(o, d, max_range);
      ASSERT_NEAR(got, expected, 1e-9) << "trial " << trial << " query " << q;
      (expected < max_range ? hits : misses)++;
    }
  }
  EXPECT_GT(hits, 500);  // the test exercises both outcomes
  EXPECT_GT(misses, 100);
}

TEST(GridRayCaster, ExactInGeneratedIndoorWorld) {
  Rng rng(5);
  auto grid = std::make_shared<const OccupancyGrid>(generate_indoor_world({}, rng));
  const GridRayCaster caster(grid);
  // Reference by fine marching with exact cell-boundary refinement is too slow for
  // 1M cells; compare against brute force on a window around the origin instead.
  for (int q = 0; q < 40; ++q) {
    Vec2 o;
    do {
      o = {rng.uniform(5, 45), rng.uniform(5, 45)};
    } while (grid->is_obstacle(o));
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 d{std::cos(a), std::sin(a)};
    const double got = caster.cast(o, d, 25.0);
    // March along the ray in 1 mm steps to bracket the answer.
    double t = 0.0;
    while (t < 25.0 && !grid->is_obstacle(o + d * t)) t += 1e-3;
    if (t >= 25.0) {
      EXPECT_EQ(got, 25.0);
    } else {
      EXPECT_LE(got, t + 1e-9);
      EXPECT_GT(got, t - 1.1e-3);
    }
  }
}

TEST(GridRayCaster, InsideAnObstacleIsZeroAndEmptyGridIsMaxRange) {
  OccupancyGrid g(GridGeometry{20, 20, 0.1, {0, 0}});
  auto empty = std::make_shared<const OccupancyGrid>(g);
  EXPECT_EQ(GridRayCaster(empty).cast({1.0, 1.0}, {1, 0}, 5.0), 5.0);
  g.fill_rect({10, 10}, {10, 10}, OccupancyGrid::kOccupied);
  auto one = std::make_shared<const OccupancyGrid>(g);
  const GridRayCaster caster(one);
  EXPECT_EQ(caster.cast({1.05, 1.05}, {1, 0}, 5.0), 0.0);
  EXPECT_NEAR(caster.cast({0.05, 1.05}, {1, 0}, 5.0), 0.95, 1e-12);
  EXPECT_NEAR(caster.cast({0.05, 1.05}, {1, 0}, 0.5), 0.5, 1e-12);
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/sensor/grid_ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "hrlnav/core/random.hpp"
#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/map/procedural_worlds.hpp"

#include "support/reference_ray_caster.hpp"

namespace hrlnav {
namespace {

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
      const Vec2 o{g.origin.x + rng.uniform(-0.2, 1.2) * g.width_m(),
                   g.origin.y + rng.uniform(-0.2, 1.2) * g.height_m()};
      double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      if (q % 10 == 0) a = (q / 10) * std::numbers::pi / 2;  // axis-aligned rays too
      const Vec2 d{std::cos(a), std::sin(a)};
      const double max_range = rng.uniform(0.5, 1.5) * g.width_m();
      const double expected = testing::brute_force_cast(*grid, o, d, max_range);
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

namespace hrlnav {
namespace {

/// A 64 x 48 grid at 0.05 m with speckle and a few single-cell diagonal pairs, the
/// kind of clutter SLAM maps have and generated worlds lack.
std::shared_ptr<const OccupancyGrid> speckled_grid() {
  OccupancyGrid g(GridGeometry{64, 48, 0.05, {-1.0, 2.0}});
  Rng rng(11);
  for (auto& c : g.cells()) c = rng.bernoulli(0.03) ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  for (int k = 4; k < 40; k += 6) {
    g.fill_rect({k, k}, {k, k}, OccupancyGrid::kOccupied);
    g.fill_rect({k + 1, k + 1}, {k + 1, k + 1}, OccupancyGrid::kOccupied);
  }
  return std::make_shared<const OccupancyGrid>(std::move(g));
}

TEST(GridRayCaster, RaysAlongGridLinesAndThroughCornersMatchTheTextbookTraversal) {
  auto grid = speckled_grid();
  const GridRayCaster caster(grid);
  const GridGeometry& g = grid->geometry();
  int hits = 0;
  // Cell corners as origins, rays along the axes, the diagonals and a hair off
  // them: the cases where a jump's landing cell is decided by rounding.
  for (int y = 1; y < g.height; y += 3) {
    for (int x = 1; x < g.width; x += 3) {
      const Vec2 o{g.origin.x + x * g.resolution, g.origin.y + y * g.resolution};
      if (grid->is_obstacle(o)) continue;
      for (int k = 0; k < 8; ++k) {
        for (double off : {0.0, 1e-15, -1e-15, 1e-9}) {
          const double a = k * std::numbers::pi / 4 + off;
          const Vec2 d{std::cos(a), std::sin(a)};
          const double expected = testing::textbook_cast(*grid, o, d, 4.0);
          ASSERT_NEAR(caster.cast(o, d, 4.0), expected, 1e-9) << "corner (" << x << ", " << y << ") angle " << a;
          hits += expected < 4.0 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(GridRayCaster, EndsForOriginsFarAwayAndNonFiniteInput) {
  auto grid = speckled_grid();
  const GridRayCaster caster(grid);
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Vec2 toward{-0.6, -0.8};
  // Far beyond max range: nothing within reach, whatever rounding does at that scale.
  for (double far : {1e6, 1e15, 1e300}) {
    EXPECT_EQ(caster.cast({far, far}, toward, 25.0), 25.0) << far;
  }
  // From far away with a range that reaches the grid: ends, within [0, range].
  const double r = caster.cast({1e15, 1e15}, {-std::sqrt(0.5), -std::sqrt(0.5)}, 1e16);
  EXPECT_GE(r, 0.0);
  EXPECT_LE(r, 1e16);
  EXPECT_TRUE(std::isnan(caster.cast({kNan, 3.0}, {1, 0}, 5.0)));
  EXPECT_TRUE(std::isnan(caster.cast({0.0, 3.0}, {kNan, 0}, 5.0)));
  EXPECT_TRUE(std::isnan(caster.cast({kInf, 3.0}, {1, 0}, 5.0)));
  EXPECT_EQ(caster.cast({0.0, 3.0}, {0, 0}, 5.0), 5.0);  // no direction: nothing is hit
  EXPECT_EQ(caster.cast({0.0, 3.0}, {1, 0}, 0.0), 0.0);
  // A component too small to invert counts as zero: along the bottom edge of row 0.
  OccupancyGrid row(GridGeometry{16, 1, 0.05, {0.0, 0.0}});
  row.fill_rect({4, 0}, {15, 0}, OccupancyGrid::kOccupied);
  const GridRayCaster along(std::make_shared<const OccupancyGrid>(row));
  EXPECT_NEAR(along.cast({1e-270, 0.0}, {1.0, -1.7e-310}, 1.45), 0.2, 1e-12);
}

}  // namespace
}  // namespace hrlnav

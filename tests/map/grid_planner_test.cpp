#include "hrlnav/map/grid_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "hrlnav/core/random.hpp"

namespace hrlnav {
namespace {

/// A cost map with no inflation, so blocked == occupied.
CostMap as_cost_map(const OccupancyGrid& grid) { return CostMap(grid, {grid.resolution(), 0.0}); }

/// Breadth-first search path length (4-connected), or -1.
int bfs_length(const CostMap& cost, CellIndex s, CellIndex t) {
  const GridGeometry& g = cost.geometry();
  if (cost.is_blocked(s) || cost.is_blocked(t)) return -1;
  std::vector<int> dist(g.size(), -1);
  std::queue<CellIndex> q;
  dist[g.index(s)] = 0;
  q.push(s);
  while (!q.empty()) {
    const CellIndex c = q.front();
    q.pop();
    if (c == t) return dist[g.index(c)];
    const CellIndex nbs[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const CellIndex nb : nbs) {
      if (cost.is_blocked(nb) || dist[g.index(nb)] >= 0) continue;
      dist[g.index(nb)] = dist[g.index(c)] + 1;
      q.push(nb);
    }
  }
  return -1;
}

TEST(GridPlanner, FourConnectedIsShortestOnRandomMaps) {
  Rng rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    OccupancyGrid grid(GridGeometry{30, 25, 1.0, {0, 0}});
    for (int y = 0; y < 25; ++y) {
      for (int x = 0; x < 30; ++x) {
        if (rng.bernoulli(0.3)) grid.set({x, y}, OccupancyGrid::kOccupied);
      }
    }
    const CostMap cost = as_cost_map(grid);
    GridPlanner planner(cost, Connectivity::kFour);
    for (int q = 0; q < 10; ++q) {
      const CellIndex s{static_cast<int>(rng.uniform_int(0, 29)), static_cast<int>(rng.uniform_int(0, 24))};
      const CellIndex t{static_cast<int>(rng.uniform_int(0, 29)), static_cast<int>(rng.uniform_int(0, 24))};
      const int ref = bfs_length(cost, s, t);
      const auto path = planner.plan(s, t);
      ASSERT_EQ(path.has_value(), ref >= 0);
      if (!path) continue;
      EXPECT_NEAR(path->length_m, ref, 1e-9);
      ASSERT_EQ(path->cells.front(), s);
      ASSERT_EQ(path->cells.back(), t);
      for (std::size_t i = 1; i < path->cells.size(); ++i) {
        const int step =
            std::abs(path->cells[i].x - path->cells[i - 1].x) + std::abs(path->cells[i].y - path->cells[i - 1].y);
        ASSERT_EQ(step, 1);
        ASSERT_FALSE(cost.is_blocked(path->cells[i]));
      }
    }
  }
}

TEST(GridPlanner, EightConnectedTakesDiagonalsWithoutCuttingCorners) {
  OccupancyGrid grid(GridGeometry{10, 10, 1.0, {0, 0}});
  const CostMap open = as_cost_map(grid);
  GridPlanner planner(open, Connectivity::kEight);
  const auto path = planner.plan(CellIndex{0, 0}, CellIndex{9, 9});
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length_m, 9 * std::numbers::sqrt2, 1e-9);

  grid.set({1, 0}, OccupancyGrid::kOccupied);
  const CostMap corner = as_cost_map(grid);
  GridPlanner p2(corner, Connectivity::kEight);
  const auto around = p2.plan(CellIndex{0, 0}, CellIndex{1, 1});
  ASSERT_TRUE(around);
  EXPECT_NEAR(around->length_m, 2.0, 1e-9);  // up, then right: no diagonal past the corner
}

TEST(GridPlanner, EightConnectedFindsLongRoutesWheneverOneExists) {
  // Long diagonal-rich routes: with float path costs the sums of sqrt(2) steps
  // drifted past the stale-entry tolerance and the search gave up on reachable goals.
  OccupancyGrid grid(GridGeometry{80, 80, 0.25, {0, 0}});
  for (int x = 0; x < 60; ++x) {
    for (int y = 38; y < 42; ++y) grid.set({x, y}, OccupancyGrid::kOccupied);
  }
  const CostMap cost = as_cost_map(grid);
  GridPlanner planner(cost, Connectivity::kEight);
  Rng rng(11);
  for (int q = 0; q < 50; ++q) {
    const CellIndex s{static_cast<int>(rng.uniform_int(0, 79)), static_cast<int>(rng.uniform_int(0, 37))};
    const CellIndex t{static_cast<int>(rng.uniform_int(0, 79)), static_cast<int>(rng.uniform_int(42, 79))};
    ASSERT_GE(bfs_length(cost, s, t), 0);
    const auto path = planner.plan(s, t);
    ASSERT_TRUE(path.has_value()) << "query " << q;
    EXPECT_EQ(path->cells.back(), t);
  }
}

TEST(GridPlanner, BlockedEndsOrNoRouteGiveNothing) {
  OccupancyGrid grid(GridGeometry{10, 10, 1.0, {0, 0}});
  grid.fill_rect({5, 0}, {5, 9}, OccupancyGrid::kOccupied);
  const CostMap cost = as_cost_map(grid);
  GridPlanner planner(cost);
  EXPECT_FALSE(planner.plan(CellIndex{0, 0}, CellIndex{9, 9}));
  EXPECT_FALSE(planner.plan(CellIndex{5, 5}, CellIndex{0, 0}));
  EXPECT_FALSE(planner.plan(CellIndex{-1, 0}, CellIndex{0, 0}));
  EXPECT_TRUE(planner.plan(Vec2{0.5, 0.5}, Vec2{4.5, 9.5}));
}

TEST(Waypoints, EvenlySpacedEndingAtTheGoal) {
  const std::vector<Vec2> path{{0, 0}, {3, 0}, {3, 4.5}};
  const auto wps = extract_waypoints(path, 2.0);
  ASSERT_EQ(wps.size(), 4U);  // at 2, 4, 6 m of arc length, then the end (7.5 m)
  EXPECT_NEAR(wps[0].x, 2.0, 1e-12);
  EXPECT_NEAR(wps[1].x, 3.0, 1e-12);
  EXPECT_NEAR(wps[1].y, 1.0, 1e-12);
  EXPECT_NEAR(wps[2].y, 3.0, 1e-12);
  EXPECT_EQ(wps[3], (Vec2{3, 4.5}));
  EXPECT_NEAR(polyline_length(path), 7.5, 1e-12);
  EXPECT_THROW(extract_waypoints(path, 0.0), std::invalid_argument);
  EXPECT_TRUE(extract_waypoints({}, 1.0).empty());
}

}  // namespace
}  // namespace hrlnav

namespace hrlnav {
namespace {

TEST(GridPlanner, ServesOnlyTheMapItWasMadeFor) {
  const CostMap a(OccupancyGrid(GridGeometry{10, 10, 1.0, {0, 0}}), {1.0, 0.0});
  const CostMap b(OccupancyGrid(GridGeometry{12, 10, 1.0, {0, 0}}), {1.0, 0.0});
  const GridPlanner planner(a);
  EXPECT_TRUE(planner.serves(a));
  EXPECT_FALSE(planner.serves(b));
}

TEST(GridPlanner, WeightedCellsAreCrossedOnlyWhereTheDetourCostsMore) {
  // An open 40 x 20 grid; a band of cells x = 10..29 along y = 0..9 costs 5x.
  const OccupancyGrid grid(GridGeometry{40, 20, 1.0, {0, 0}});
  const CostMap cost = as_cost_map(grid);
  GridPlanner planner(cost, Connectivity::kFour);
  std::vector<float> weights(cost.geometry().size(), 1.0F);
  for (int y = 0; y < 10; ++y) {
    for (int x = 10; x < 30; ++x) weights[cost.geometry().index({x, y})] = 5.0F;
  }
  planner.set_cell_weights(weights);
  // Along y = 5 through the band would cost 20 * 5; round it (up to y = 10 and back) 40.
  const auto around = planner.plan(CellIndex{0, 5}, CellIndex{39, 5});
  ASSERT_TRUE(around);
  for (const CellIndex c : around->cells) EXPECT_FALSE(c.x >= 10 && c.x < 30 && c.y < 10) << c.x << ", " << c.y;
  EXPECT_DOUBLE_EQ(around->length_m, 49.0);  // unweighted length: 39 along, 5 up, 5 down
  // Into the band's middle there is no way round: it is entered from above, where it is
  // thinnest (5 weighted cells down from y = 10) rather than from its side (10 cells in).
  const auto into = planner.plan(CellIndex{0, 5}, CellIndex{20, 5});
  ASSERT_TRUE(into);
  int weighted = 0;
  for (const CellIndex c : into->cells) weighted += (c.x >= 10 && c.x < 30 && c.y < 10) ? 1 : 0;
  EXPECT_EQ(weighted, 5);
  // Without weights the straight line again.
  planner.set_cell_weights({});
  EXPECT_DOUBLE_EQ(planner.plan(CellIndex{0, 5}, CellIndex{39, 5})->length_m, 39.0);
}

TEST(GridPlanner, RefusesCellWeightsOfTheWrongSizeOrBelowOne) {
  const OccupancyGrid grid(GridGeometry{10, 10, 1.0, {0, 0}});
  const CostMap cost = as_cost_map(grid);
  GridPlanner planner(cost);
  EXPECT_THROW(planner.set_cell_weights(std::vector<float>(99, 1.0F)), std::invalid_argument);
  std::vector<float> w(100, 1.0F);
  w[3] = 0.5F;
  EXPECT_THROW(planner.set_cell_weights(w), std::invalid_argument);
  w[3] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(planner.set_cell_weights(w), std::invalid_argument);
  w[3] = 2.0F;
  EXPECT_NO_THROW(planner.set_cell_weights(w));
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/map/cost_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hrlnav {
namespace {

OccupancyGrid empty_room(int cells, double res) {
  GridGeometry g{cells, cells, res, {0, 0}};
  OccupancyGrid grid(g, OccupancyGrid::kFree);
  return grid;
}

TEST(GridGeometry, PointsTooFarToIndexOrNaNLieOutsideTheGrid) {
  GridGeometry g;
  g.width = g.height = 100;
  g.resolution = 0.05;
  for (const Vec2 p : {Vec2{6.7e35, 3.0}, Vec2{-6.7e35, 3.0}, Vec2{3.0, 1e300}, Vec2{std::nan(""), 3.0}}) {
    EXPECT_FALSE(g.contains(g.world_to_cell(p))) << p.x << ", " << p.y;  // and no int overflow (UBSan)
  }
  EXPECT_EQ(g.world_to_cell({1.01, 2.01}).x, 20);
  EXPECT_EQ(g.world_to_cell({-0.01, 2.01}).x, -1);
}

TEST(CostMap, InflatesObstaclesByTheRadius) {
  OccupancyGrid grid = empty_room(200, 0.05);                        // 10 m
  grid.fill_rect({100, 100}, {100, 100}, OccupancyGrid::kOccupied);  // one cell at (5.025, 5.025)
  const CostMap cost(grid, {0.25, 1.0});
  EXPECT_EQ(cost.geometry().width, 40);
  EXPECT_TRUE(cost.is_blocked(cost.geometry().world_to_cell({5.0, 5.0})));
  EXPECT_TRUE(cost.is_blocked(cost.geometry().world_to_cell({5.6, 5.1})));   // ~0.6 m away
  EXPECT_FALSE(cost.is_blocked(cost.geometry().world_to_cell({6.6, 5.1})));  // ~1.5 m away
  EXPECT_FALSE(cost.is_free({5.0, 5.0}));
  EXPECT_TRUE(cost.is_free({2.0, 2.0}));
  EXPECT_NEAR(cost.clearance(cost.geometry().world_to_cell({2.125, 5.125})), 3.0, 1e-6);
}

TEST(CostMap, OutsideTheMapIsBlockedAndFreeCellsAreListed) {
  OccupancyGrid grid = empty_room(40, 0.25);
  const CostMap cost(grid, {0.25, 1.0});
  EXPECT_TRUE(cost.is_blocked({-1, 0}));
  EXPECT_TRUE(cost.is_blocked({0, 40}));
  EXPECT_EQ(cost.free_cells().size(), 40U * 40U);  // no obstacles at all
}

TEST(CostMap, NonDividingResolutionsStillCoverTheMap) {
  GridGeometry g{100, 50, 0.06, {-1.0, 2.0}};
  OccupancyGrid grid(g, OccupancyGrid::kFree);
  grid.fill_rect({99, 0}, {99, 49}, OccupancyGrid::kOccupied);  // the right-most column
  const CostMap cost(grid, {0.25, 0.5});
  EXPECT_EQ(cost.geometry().width, 24);  // ceil(6.0 / 0.25)
  EXPECT_EQ(cost.geometry().height, 12);
  EXPECT_TRUE(cost.is_blocked({23, 5}));
  EXPECT_FALSE(cost.is_blocked({10, 5}));
}

}  // namespace
}  // namespace hrlnav

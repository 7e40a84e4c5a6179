#include "hrlnav/planning/route_guide.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hrlnav {
namespace {

/// A 20 m x 10 m room at 0.1 m cells, walled all round, with a wall across the
/// middle from the left side to x = 15 m: from the lower-left to the upper-left
/// corner the only way is round its right end (a U-turn, like the corridor world).
OccupancyGrid u_turn_room() {
  OccupancyGrid grid(GridGeometry{200, 100, 0.1, {0, 0}});
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 200; ++x) {
      const bool border = x == 0 || y == 0 || x == 199 || y == 99;
      const bool wall = y >= 48 && y <= 52 && x < 150;
      if (border || wall) grid.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  return grid;
}

CostMap cost_map_of(const OccupancyGrid& grid, double inflation) { return CostMap(grid, {0.25, inflation}); }

/// The U-turn room, its cost map (0.5 m inflation) and a guide with a 3 m lookahead.
class URoom : public ::testing::Test {
 protected:
  const OccupancyGrid grid = u_turn_room();
  const CostMap cost = cost_map_of(grid, 0.5);
  RouteGuide guide{cost, {3.0, 1.5, 2.0, 0.6}};
};

TEST_F(URoom, LeadsRoundTheWallInsteadOfStraightAtTheGoal) {
  const Vec2 start{2.0, 2.5}, goal{2.0, 7.5};
  ASSERT_TRUE(guide.reset(start, goal));
  // The route goes round the wall's end: it reaches x > 15 m.
  double max_x = 0.0;
  for (const Vec2 p : guide.route()) max_x = std::max(max_x, p.x);
  EXPECT_GT(max_x, 15.0);
  const Vec2 carrot = guide.target(start);
  EXPECT_NEAR(distance(carrot, start), 3.0, 0.5);  // 3 m of route ahead (nearly straight here)
  EXPECT_GT(carrot.x, start.x + 2.0);              // along the lower corridor, away from the goal
  EXPECT_LT(carrot.y, 4.8);

  // Hopping 0.25 m towards each carrot (pure pursuit) gets to the goal without
  // touching a wall or leaving the route.
  Vec2 robot = start;
  int hops = 0;
  while (distance(robot, goal) > 0.5 && hops < 400) {
    const Vec2 t = guide.target(robot);
    const Vec2 d = t - robot;
    robot = robot + d * std::min(1.0, 0.25 / std::max(1e-9, d.norm()));
    EXPECT_FALSE(grid.is_obstacle(robot)) << "hop " << hops;
    ++hops;
  }
  EXPECT_LE(distance(robot, goal), 0.5);
  EXPECT_EQ(guide.replans(), 0);
  EXPECT_GT(hops, 100);  // the route is ~30 m long: the straight 5 m was never taken
}

TEST_F(URoom, TheLastLookaheadAimsAtTheGoalItself) {
  const Vec2 start{2.0, 2.5}, goal{6.0, 2.5};
  ASSERT_TRUE(guide.reset(start, goal));
  const Vec2 near_goal{4.5, 2.5};
  EXPECT_EQ(guide.target(near_goal), goal);
}

TEST_F(URoom, ReplansWhenTheRobotLeavesTheRoute) {
  ASSERT_TRUE(guide.reset({2.0, 2.5}, {2.0, 7.5}));
  (void)guide.target({2.0, 2.5});
  // Pushed (say, by a crowd) 1.7 m sideways to (5, 1): off the route.
  const Vec2 pushed{5.0, 1.0};
  const Vec2 carrot = guide.target(pushed);
  EXPECT_EQ(guide.replans(), 1);
  EXPECT_NEAR(distance(carrot, pushed), 3.0, 0.6);  // measured from where the robot is now
  EXPECT_LT(distance(guide.route().front(), pushed), 0.8);
}

TEST(RouteGuide, StartsInsideTheInflationAreSnappedToFreeCells) {
  const OccupancyGrid grid = u_turn_room();
  const CostMap cost = cost_map_of(grid, 1.0);
  RouteGuide guide(cost, {3.0, 1.5, 2.0, 0.6});
  const Vec2 start{2.0, 0.5};  // 0.4 m from the outer wall: inside the 1 m inflation
  ASSERT_TRUE(cost.is_blocked(cost.geometry().world_to_cell(start)));
  EXPECT_TRUE(guide.reset(start, {2.0, 7.5}));
  EXPECT_TRUE(guide.has_route());
}

TEST(RouteGuide, WithoutARouteTheCarrotIsTheGoal) {
  OccupancyGrid grid = u_turn_room();
  // Close the gap at the wall's right end: the upper half is unreachable.
  for (int y = 48; y <= 52; ++y) {
    for (int x = 150; x < 200; ++x) grid.set({x, y}, OccupancyGrid::kOccupied);
  }
  const CostMap cost = cost_map_of(grid, 0.5);
  RouteGuide guide(cost);
  const Vec2 goal{2.0, 7.5};
  EXPECT_FALSE(guide.reset({2.0, 2.5}, goal));
  EXPECT_FALSE(guide.has_route());
  EXPECT_EQ(guide.target({2.0, 2.5}), goal);
}

TEST(RouteGuide, RejectsBadConfigurationsNamingTheField) {
  const OccupancyGrid grid = u_turn_room();
  const CostMap cost = cost_map_of(grid, 0.5);
  try {
    RouteGuide guide(cost, {-1.0, 1.5, 2.0, 0.6});
    FAIL() << "a negative lookahead was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate({3.0, 0.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(validate({3.0, 1.5, -1.0}), std::invalid_argument);
  EXPECT_THROW(validate({3.0, 1.5, 2.0, -0.1}), std::invalid_argument);
  EXPECT_NO_THROW(validate({}));
}

}  // namespace
}  // namespace hrlnav

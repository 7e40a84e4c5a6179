#include "hrlnav/planning/route_guide.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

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

/// The U-turn room and a guide with 0.5 m inflation and a 3 m lookahead.
class URoom : public ::testing::Test {
 protected:
  const OccupancyGrid grid = u_turn_room();
  RouteGuide guide{grid, {.inflation_m = 0.5, .lookahead_m = 3.0, .clearance_m = 0.6}};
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

TEST(RouteGuide, KeepsTheOldRouteWhenNoneLeadsOnFromWhereTheRobotWasPushed) {
  // A walled 20 m x 10 m room with a closed 4 m x 3 m box in its upper right.
  OccupancyGrid grid(GridGeometry{200, 100, 0.1, {0, 0}});
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 200; ++x) {
      const bool border = x == 0 || y == 0 || x == 199 || y == 99;
      const bool box = x >= 120 && x <= 160 && y >= 60 && y <= 90 && (x <= 121 || x >= 159 || y <= 61 || y >= 89);
      if (border || box) grid.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  RouteGuide guide(grid, {.inflation_m = 0.5});
  const Vec2 goal{18.0, 2.0};
  ASSERT_TRUE(guide.reset({2.0, 2.0}, goal));
  const std::vector<Vec2> route = guide.route();
  (void)guide.target({2.0, 2.0});
  // Inside the box no route leads out: the guide keeps the old route, and its
  // carrot is a point of it, not the goal straight through the box's wall.
  const Vec2 carrot = guide.target({14.0, 7.5});
  EXPECT_EQ(guide.failed_replans(), 1);
  EXPECT_EQ(guide.replans(), 0);
  EXPECT_EQ(guide.route(), route);
  EXPECT_NE(carrot, goal);
  EXPECT_NE(std::find(route.begin(), route.end(), carrot), route.end());
  // Every later call off the route tries again; back on it, following goes on.
  (void)guide.target({14.0, 7.5});
  EXPECT_EQ(guide.failed_replans(), 2);
  const Vec2 on_route = guide.target({3.0, 2.0});
  EXPECT_GT(on_route.x, 3.0 + 2.0);
  EXPECT_EQ(guide.failed_replans(), 2);
  EXPECT_EQ(guide.replans(), 0);
}

TEST(RouteGuide, StartsInsideTheInflationAreSnappedToFreeCells) {
  const OccupancyGrid grid = u_turn_room();
  RouteGuide guide(grid, {.inflation_m = 1.0});
  const Vec2 start{2.0, 0.3};  // 0.2 m from the outer wall: inside even the halved inflation
  const CostMap narrow(grid, {0.25, 0.5});
  ASSERT_TRUE(narrow.is_blocked(narrow.geometry().world_to_cell(start)));
  EXPECT_TRUE(guide.reset(start, {2.0, 7.5}));
  EXPECT_TRUE(guide.has_route());
}

TEST(RouteGuide, WithoutARouteTheCarrotIsTheGoal) {
  OccupancyGrid grid = u_turn_room();
  // Close the gap at the wall's right end: the upper half is unreachable.
  for (int y = 48; y <= 52; ++y) {
    for (int x = 150; x < 200; ++x) grid.set({x, y}, OccupancyGrid::kOccupied);
  }
  RouteGuide guide(grid);
  const Vec2 goal{2.0, 7.5};
  EXPECT_FALSE(guide.reset({2.0, 2.5}, goal));
  EXPECT_FALSE(guide.has_route());
  EXPECT_EQ(guide.target({2.0, 2.5}), goal);
}

TEST(RouteGuide, SqueezesThroughANarrowGapOnlyWhenThereIsNoOtherWay) {
  OccupancyGrid grid = u_turn_room();
  // Narrow the way round the wall's end to a 1.4 m gap (x = 18.5-19.9 m): too narrow
  // for the 1 m inflation on both sides, wide enough for half of it.
  for (int y = 48; y <= 52; ++y) {
    for (int x = 150; x < 185; ++x) grid.set({x, y}, OccupancyGrid::kOccupied);
  }
  RouteGuide guide(grid, {.inflation_m = 1.0});
  ASSERT_TRUE(guide.reset({2.0, 2.5}, {2.0, 7.5}));
  double max_x = 0.0;
  for (const Vec2 p : guide.route()) max_x = std::max(max_x, p.x);
  EXPECT_GT(max_x, 18.5);
  // It threads the gap's middle (x = 19.2 m) and keeps the full 1 m from the walls
  // everywhere else, where the 2.4 m wide halves of the room leave room for it.
  const Vec2 gap{19.2, 5.0};
  const CostMap wide_map(grid, {0.25, 0.99});
  for (const Vec2 p : guide.route()) {
    if (p.y > 4.8 && p.y < 5.2) EXPECT_NEAR(p.x, gap.x, 0.15) << "in the gap at y = " << p.y;
    const bool near_an_end = distance(p, guide.route().front()) < 1.0 || distance(p, guide.route().back()) < 1.0;
    if (distance(p, gap) > 1.5 && !near_an_end) {
      EXPECT_FALSE(wide_map.is_blocked(wide_map.geometry().world_to_cell(p))) << p.x << ", " << p.y;
    }
  }
  // At weight 1 (the half inflation everywhere) it cuts a corner inside the 1 m.
  RouteGuide hugging(grid, {.inflation_m = 1.0, .near_wall_weight = 1.0});
  ASSERT_TRUE(hugging.reset({2.0, 2.5}, {2.0, 7.5}));
  int near_walls = 0;
  for (const Vec2 p : hugging.route()) {
    const bool near_an_end = distance(p, hugging.route().front()) < 1.0 || distance(p, hugging.route().back()) < 1.0;
    if (distance(p, gap) > 1.5 && !near_an_end) near_walls += wide_map.is_blocked(wide_map.geometry().world_to_cell(p));
  }
  EXPECT_GE(near_walls, 1);
  // In the open the route keeps the full inflation from the walls.
  RouteGuide open(u_turn_room(), {.inflation_m = 1.0});
  ASSERT_TRUE(open.reset({2.0, 2.5}, {2.0, 7.5}));
  const CostMap wide(u_turn_room(), {0.25, 0.99});
  for (const Vec2 p : open.route()) {
    if (distance(p, open.route().front()) > 1.0 && distance(p, open.route().back()) > 1.0) {
      EXPECT_FALSE(wide.is_blocked(wide.geometry().world_to_cell(p))) << p.x << ", " << p.y;
    }
  }
}

TEST(RouteGuide, RejectsBadConfigurationsNamingTheField) {
  const OccupancyGrid grid = u_turn_room();
  try {
    RouteGuide guide(grid, {.lookahead_m = -1.0});
    FAIL() << "a negative lookahead was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate({.inflation_m = 0.0}), std::invalid_argument);
  EXPECT_THROW(validate({.replan_distance_m = 0.0}), std::invalid_argument);
  EXPECT_THROW(validate({.snap_radius_m = -1.0}), std::invalid_argument);
  EXPECT_THROW(validate({.clearance_m = -0.1}), std::invalid_argument);
  try {
    validate({.near_wall_weight = 0.5});
    FAIL() << "a weight below 1 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("near_wall_weight"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(validate({}));
}

}  // namespace
}  // namespace hrlnav

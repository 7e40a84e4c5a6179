#include "hrlnav/map/rooms_world.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <stdexcept>

#include "hrlnav/map/cost_map.hpp"
#include "hrlnav/map/grid_planner.hpp"

namespace hrlnav {
namespace {

/// Free cells reachable 4-connected from `start`, and all free cells.
std::pair<std::size_t, std::size_t> reachable_and_free(const OccupancyGrid& g, CellIndex start) {
  std::vector<std::uint8_t> seen(g.cells().size(), 0);
  std::queue<CellIndex> q;
  q.push(start);
  seen[g.geometry().index(start)] = 1;
  std::size_t reached = 0;
  while (!q.empty()) {
    const CellIndex c = q.front();
    q.pop();
    ++reached;
    const CellIndex nbs[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const CellIndex nb : nbs) {
      if (!g.geometry().contains(nb) || g.is_obstacle(nb)) continue;
      const std::size_t i = g.geometry().index(nb);
      if (seen[i] == 0) {
        seen[i] = 1;
        q.push(nb);
      }
    }
  }
  return {reached, g.counts().free};
}

/// Widths of the free runs along one row or column that lie between two wall cells:
/// the doors a straight line through the floor crosses, and the rooms between them.
std::vector<double> free_runs(const OccupancyGrid& g, bool along_x, int line) {
  std::vector<double> runs;
  int run = 0;
  const int n = along_x ? g.width() : g.height();
  for (int i = 0; i < n; ++i) {
    const CellIndex c = along_x ? CellIndex{i, line} : CellIndex{line, i};
    if (g.is_obstacle(c)) {
      if (run > 0) runs.push_back(run * g.resolution());
      run = 0;
    } else {
      ++run;
    }
  }
  return runs;
}

TEST(RoomsWorld, AWalledFloorOfRoomsThatAllReachEachOtherThroughDoors) {
  const RoomsWorldConfig c;
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 4ULL, 5ULL}) {
    Rng rng(seed);
    const OccupancyGrid g = generate_rooms_world(c, rng);
    ASSERT_EQ(g.width(), 600);
    EXPECT_DOUBLE_EQ(g.geometry().width_m(), 30.0);
    for (int i = 0; i < g.width(); ++i) {
      ASSERT_TRUE(g.is_obstacle(CellIndex{i, 0}));
      ASSERT_TRUE(g.is_obstacle(CellIndex{0, i}));
    }
    // Recursive division with one door per wall: a single free space...
    const auto [reached, free] = reachable_and_free(g, {10, 10});
    EXPECT_EQ(reached, free) << "seed " << seed;
    // ...divided into rooms: the floor has inner walls, so a walk along its middle
    // crosses several free stretches, none longer than the floor.
    std::size_t stretches = 0;
    for (int line : {150, 300, 450}) {
      stretches += free_runs(g, true, line).size() + free_runs(g, false, line).size();
    }
    EXPECT_GT(stretches, 6U) << "seed " << seed;
  }
}

TEST(RoomsWorld, ItsDoorsAreAsNarrowAsConfiguredAndTheRobotsRoutesGoThroughThem) {
  RoomsWorldConfig c;
  c.min_door = 1.6;
  c.max_door = 1.6;
  c.furniture_probability = 0.0;
  Rng rng(7);
  const OccupancyGrid g = generate_rooms_world(c, rng);
  // With 0.5 m of inflation a 1.6 m door stays open to the planner: every free
  // cost-map cell is reachable from any other. 1 m would close the doors.
  const auto all_reachable = [&](double inflation) {
    const CostMap cost(g, CostMapConfig{0.25, inflation});
    GridPlanner planner(cost, Connectivity::kFour);
    Rng pick(11);
    const Vec2 from = cost.random_free_point(pick);
    for (int k = 0; k < 30; ++k) {
      if (!planner.plan(from, cost.random_free_point(pick))) return false;
    }
    return true;
  };
  EXPECT_TRUE(all_reachable(0.5));
  EXPECT_FALSE(all_reachable(1.0));
}

TEST(RoomsWorld, SameSeedSameFloor) {
  Rng a(3);
  Rng b(3);
  Rng other(4);
  const OccupancyGrid first = generate_rooms_world({}, a);
  EXPECT_EQ(first.cells(), generate_rooms_world({}, b).cells());
  EXPECT_NE(first.cells(), generate_rooms_world({}, other).cells());
}

TEST(RoomsWorld, RejectsInconsistentConfigs) {
  Rng rng(1);
  RoomsWorldConfig wide_doors;
  wide_doors.min_door = 3.8;  // wider than the smallest room's wall leaves room for
  wide_doors.max_door = 3.9;
  EXPECT_THROW(generate_rooms_world(wide_doors, rng), std::invalid_argument);
  RoomsWorldConfig inverted;
  inverted.max_room = 2.0;
  EXPECT_THROW(generate_rooms_world(inverted, rng), std::invalid_argument);
  RoomsWorldConfig tiny;
  tiny.size = 3.0;
  EXPECT_THROW(generate_rooms_world(tiny, rng), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/map/procedural_worlds.hpp"

#include <gtest/gtest.h>

#include <queue>

namespace hrlnav {
namespace {

/// Number of 4-connected free components.
int free_components(const OccupancyGrid& g) {
  std::vector<std::uint8_t> seen(g.cells().size(), 0);
  int components = 0;
  for (std::size_t start = 0; start < seen.size(); ++start) {
    if (seen[start] != 0 || g.cells()[start] != OccupancyGrid::kFree) continue;
    ++components;
    std::queue<std::size_t> q;
    q.push(start);
    seen[start] = 1;
    while (!q.empty()) {
      const CellIndex c = g.geometry().cell_of(q.front());
      q.pop();
      const CellIndex nbs[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
      for (const CellIndex nb : nbs) {
        if (!g.geometry().contains(nb)) continue;
        const std::size_t i = g.geometry().index(nb);
        if (seen[i] == 0 && g.cells()[i] == OccupancyGrid::kFree) {
          seen[i] = 1;
          q.push(i);
        }
      }
    }
  }
  return components;
}

TEST(IndoorWorld, FiftyMetresOfConnectedCorridorsWithSolidRim) {
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    Rng rng(seed);
    const OccupancyGrid g = generate_indoor_world({}, rng);
    EXPECT_EQ(g.width(), 1000);
    EXPECT_EQ(g.height(), 1000);
    EXPECT_DOUBLE_EQ(g.geometry().width_m(), 50.0);
    const auto c = g.counts();
    EXPECT_GT(c.free, g.cells().size() / 5);
    EXPECT_GT(c.occupied, g.cells().size() / 10);
    // The margin keeps the outer ring of the map solid.
    for (int i = 0; i < 1000; ++i) {
      ASSERT_TRUE(g.is_obstacle(CellIndex{i, 0}));
      ASSERT_TRUE(g.is_obstacle(CellIndex{0, i}));
    }
    // Corridors grow as a tree from the centre: one connected free space.
    EXPECT_EQ(free_components(g), 1);
  }
}

TEST(IndoorWorld, SameSeedSameWorld) {
  Rng a(9);
  Rng b(9);
  Rng c(10);
  const OccupancyGrid ga = generate_indoor_world({}, a);
  EXPECT_EQ(ga.cells(), generate_indoor_world({}, b).cells());
  EXPECT_NE(ga.cells(), generate_indoor_world({}, c).cells());
}

TEST(OutdoorWorld, BorderAndSmallSquareObstacles) {
  Rng rng(4);
  OutdoorWorldConfig cfg;
  const OccupancyGrid g = generate_outdoor_world(cfg, rng);
  EXPECT_EQ(g.width(), 400);
  EXPECT_DOUBLE_EQ(g.geometry().width_m(), 20.0);
  for (int i = 0; i < 400; ++i) {
    for (int b = 0; b < cfg.border; ++b) {
      ASSERT_TRUE(g.is_obstacle(CellIndex{i, b}));
      ASSERT_TRUE(g.is_obstacle(CellIndex{b, i}));
    }
  }
  const std::size_t border_cells = 400 * 400 - 390 * 390;
  const std::size_t max_obstacles = 10 * 21 * 21;  // half-width <= int(10 * 1.0)
  const auto c = g.counts();
  EXPECT_GT(c.occupied, border_cells);
  EXPECT_LE(c.occupied, border_cells + max_obstacles);
}

TEST(Worlds, RejectInconsistentConfigs) {
  Rng rng(1);
  IndoorWorldConfig bad;
  bad.min_iterations = 10;
  bad.max_iterations = 5;
  EXPECT_THROW(generate_indoor_world(bad, rng), std::invalid_argument);
  OutdoorWorldConfig bad2;
  bad2.resolution = 0;
  EXPECT_THROW(generate_outdoor_world(bad2, rng), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

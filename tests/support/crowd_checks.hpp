#pragma once
// Checks every crowd model must pass, shared by the crowd tests and the learned crowd's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "hrlnav/crowd/pedestrians.hpp"
#include "hrlnav/map/procedural_worlds.hpp"

namespace hrlnav::testing {

inline bool disc_hits_wall(const OccupancyGrid& map, Vec2 p, double r) {
  const GridGeometry& g = map.geometry();
  const CellIndex lo = g.world_to_cell(p - Vec2{r, r});
  const CellIndex hi = g.world_to_cell(p + Vec2{r, r});
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (!g.contains(CellIndex{x, y}) || !map.is_obstacle(CellIndex{x, y})) continue;
      const Vec2 c = g.cell_center({x, y});
      const double dx = std::max(std::abs(p.x - c.x) - 0.5 * g.resolution, 0.0);
      const double dy = std::max(std::abs(p.y - c.y) - 0.5 * g.resolution, 0.0);
      if (dx * dx + dy * dy < r * r - 1e-9) return true;
    }
  }
  return false;
}

inline std::shared_ptr<const World> indoor_world(std::uint64_t seed) {
  Rng rng(seed);
  auto grid = std::make_shared<const OccupancyGrid>(generate_indoor_world({}, rng));
  return std::make_shared<const World>(grid, CostMapConfig{});
}

/// 15 people in an indoor world for 200 s: nobody inside a wall or another person, and
/// everyone covers at least `min_walked_share` of what their speed allows.
inline void expect_dense_crowd_keeps_clear_and_walks(std::unique_ptr<CrowdModel> model,
                                                     double min_walked_share = 0.4) {
  const auto world = indoor_world(3);
  PedestrianConfig pc;
  pc.min_count = pc.max_count = 15;
  pc.min_speed = 0.3;
  Pedestrians peds(pc, std::move(model));
  Rng rng(4);
  // Robot parked far away in a corner of rock: it should not matter here.
  const Pose2 robot{1.0, 1.0, 0.0};
  peds.reset(*world, robot, rng);
  ASSERT_EQ(peds.people().size(), 15U);
  std::vector<double> walked(15, 0.0);
  std::vector<Vec2> last;
  for (const auto& p : peds.people()) last.push_back(p.position);
  const int steps = 1000;  // 200 s
  for (int s = 0; s < steps; ++s) {
    peds.step(*world, robot, 0.2, rng);
    const auto& people = peds.people();
    for (std::size_t i = 0; i < people.size(); ++i) {
      ASSERT_FALSE(disc_hits_wall(*world->map, people[i].position, peds.radius())) << "step " << s << " person " << i;
      for (std::size_t j = i + 1; j < people.size(); ++j) {
        ASSERT_GE(distance(people[i].position, people[j].position), 2 * peds.radius() - 1e-9) << "step " << s;
      }
      walked[i] += distance(people[i].position, last[i]);
      last[i] = people[i].position;
    }
  }
  // Not frozen: everyone covers a good part of what their speed allows.
  double share_sum = 0;
  for (std::size_t i = 0; i < walked.size(); ++i) share_sum += walked[i] / (peds.people()[i].speed * 0.2 * steps);
  std::printf("mean walked share %.3f\n", share_sum / walked.size());
  for (std::size_t i = 0; i < walked.size(); ++i) {
    const double possible = peds.people()[i].speed * 0.2 * steps;
    EXPECT_GT(walked[i], min_walked_share * possible) << "person " << i << " speed " << peds.people()[i].speed;
  }
}

}  // namespace hrlnav::testing

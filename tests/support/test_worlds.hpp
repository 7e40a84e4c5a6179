#pragma once
// Small hand-made worlds shared by the tests.
#include <memory>

#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav::testing {

/// An empty room of w x h cells at 0.05 m with walls `wall` cells thick.
inline OccupancyGrid walled_room(int w, int h, int wall = 4) {
  OccupancyGrid g(GridGeometry{w, h, 0.05, {0, 0}});
  g.fill_rect({0, 0}, {w - 1, wall - 1}, OccupancyGrid::kOccupied);
  g.fill_rect({0, h - wall}, {w - 1, h - 1}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 0}, {wall - 1, h - 1}, OccupancyGrid::kOccupied);
  g.fill_rect({w - wall, 0}, {w - 1, h - 1}, OccupancyGrid::kOccupied);
  return g;
}

/// An environment on `map` with a fixed start and goal.
inline NavEnvConfig fixed_episode(OccupancyGrid map, Pose2 start, Vec2 goal, int max_steps = 300) {
  NavEnvConfig c;
  c.world = WorldKind::kFixedMap;
  c.fixed_map = std::make_shared<const OccupancyGrid>(std::move(map));
  c.start = start;
  c.goal = goal;
  c.max_steps = max_steps;
  return c;
}

}  // namespace hrlnav::testing

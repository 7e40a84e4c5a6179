#pragma once
// A static world ready for simulation: the map, its ray caster and its cost map.
// Built once per generated episode, or once and shared for a fixed map.
#include <memory>

#include "hrlnav/map/cost_map.hpp"
#include "hrlnav/map/occupancy_grid.hpp"
#include "hrlnav/sensor/grid_ray_caster.hpp"

namespace hrlnav {

struct World {
  World(std::shared_ptr<const OccupancyGrid> grid, const CostMapConfig& cost_config)
      : map(grid), caster(grid), cost_map(*grid, cost_config) {}

  std::shared_ptr<const OccupancyGrid> map;
  GridRayCaster caster;
  CostMap cost_map;
};

}  // namespace hrlnav

#pragma once
// A nav_msgs/OccupancyGrid without ROS (C++17 header: see controller_core.hpp).
#include <cstdint>
#include <vector>

namespace hrlnav::ros_bridge {

struct MapData {
  int width = 0;
  int height = 0;
  double resolution = 0.0;  ///< m per cell
  double origin_x = 0.0;    ///< lower-left corner of cell (0, 0) in the map frame (no rotation)
  double origin_y = 0.0;
  std::vector<std::int8_t> cells;  ///< row-major, row 0 at the bottom: -1 unknown, 0..100 occupancy %
};

}  // namespace hrlnav::ros_bridge

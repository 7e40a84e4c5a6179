#pragma once
// Scans of a robot standing in a box of walls, for the tests of the agents that roll
// commands out against the scan (safety shield, rotation shim).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/sensor/lidar.hpp"

namespace hrlnav::testing {

/// The scan of a robot at the origin (heading +x) inside the rectangle `walls`
/// (robot frame): every ray ends on the rectangle's boundary.
inline std::vector<float> scan_inside(const Rect& walls, const LidarConfig& config = {}) {
  const Lidar lidar(config);
  std::vector<float> scan(static_cast<std::size_t>(lidar.rays()));
  for (int i = 0; i < lidar.rays(); ++i) {
    const double c = std::cos(lidar.angle(i)), s = std::sin(lidar.angle(i));
    double t = std::numeric_limits<double>::infinity();
    if (c > 1e-12) t = std::min(t, walls.x_max / c);
    if (c < -1e-12) t = std::min(t, walls.x_min / c);
    if (s > 1e-12) t = std::min(t, walls.y_max / s);
    if (s < -1e-12) t = std::min(t, walls.y_min / s);
    scan[static_cast<std::size_t>(i)] = static_cast<float>(std::min(t, config.max_range));
  }
  return scan;
}

}  // namespace hrlnav::testing

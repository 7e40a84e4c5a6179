#pragma once
// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher 2012): for every
// cell, the distance between its centre and the centre of the nearest site cell.
#include <cstdint>
#include <span>
#include <vector>

#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

/// Squared distances in cells; +inf everywhere if there is no site. `is_site` is
/// row-major, width*height, nonzero for site cells.
std::vector<float> squared_distance_transform(int width, int height, std::span<const std::uint8_t> is_site);

/// Distances in cells (square roots of the above).
std::vector<float> distance_transform(int width, int height, std::span<const std::uint8_t> is_site);

/// Distances in cells from every cell of `grid` to its nearest obstacle cell (0 on
/// obstacles), row-major as the grid's cells.
std::vector<float> distance_to_obstacles(const OccupancyGrid& grid);

}  // namespace hrlnav

#pragma once
// The two random training worlds of the paper (PAPER.md section 3), drawn from a
// generator owned by the caller.
#include "hrlnav/core/random.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

/// Tree of L-shaped corridors carved out of solid rock, then upscaled.
struct IndoorWorldConfig {
  int coarse_size = 100;    ///< coarse grid is coarse_size x coarse_size, all occupied at first
  int min_iterations = 80;  ///< number of corridors, drawn in [min, max]
  int max_iterations = 150;
  int min_corridor_radius = 3;  ///< half-width in coarse cells, drawn in [min, max] per map
  int max_corridor_radius = 4;
  int upscale = 10;          ///< each coarse cell becomes upscale x upscale cells
  double resolution = 0.05;  ///< metres per fine cell (50 m x 50 m by default)
};

/// Open square with a border wall and square obstacles.
struct OutdoorWorldConfig {
  int size = 400;  ///< cells per side (20 m x 20 m by default)
  int border = 5;  ///< wall thickness in cells
  int obstacles = 10;
  double half_width_scale = 10.0;  ///< half-width = int(scale * u) cells, u ~ U[u_min, u_max]
  double u_min = 0.3;
  double u_max = 1.0;
  double resolution = 0.05;
};

/// Both worlds have their origin at (0, 0), the lower-left corner.
OccupancyGrid generate_indoor_world(const IndoorWorldConfig& config, Rng& rng);
OccupancyGrid generate_outdoor_world(const OutdoorWorldConfig& config, Rng& rng);

}  // namespace hrlnav

#pragma once
// A random office floor (our extension of the paper's two training worlds): a walled
// square divided into rooms by recursive division, every dividing wall with one door
// of random width, so any room reaches any other. Its doors are what the paper's
// corridor worlds (3.5-4.5 m wide passages) never show a policy: openings as narrow as
// the built-in building's 1.8 m.
#include "hrlnav/core/random.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

struct RoomsWorldConfig {
  double size = 30.0;           ///< m, the floor is size x size
  double resolution = 0.05;     ///< m per cell
  double wall_thickness = 0.2;  ///< m, outer and inner walls
  double min_room = 4.0;        ///< m: no wall closer than this to a parallel one
  double max_room = 10.0;       ///< m: a region this small on both sides is not divided further
  double min_door = 1.6;        ///< m, each door's width ~ U[min_door, max_door]
  double max_door = 2.6;
  double door_margin = 0.3;            ///< m of wall kept at each end of a door
  double furniture_probability = 0.5;  ///< per room: a desk-like block in its middle
};

/// Cost-map inflation (m) for start/goal sampling and routes in rooms worlds: the
/// paper's 1 m would close every door narrower than about 2 m; this keeps the default
/// 1.6 m ones open (as the built-in worlds' `planning_inflation` does).
inline constexpr double kRoomsPlanningInflation = 0.5;

/// Origin (0, 0) at the lower-left corner. Throws std::invalid_argument on an
/// inconsistent config (e.g. a door wider than the smallest wall can hold).
OccupancyGrid generate_rooms_world(const RoomsWorldConfig& config, Rng& rng);

}  // namespace hrlnav

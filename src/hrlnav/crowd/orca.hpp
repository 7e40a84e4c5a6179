#pragma once
// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin, Manocha 2011):
// the velocity closest to the preferred one that stays collision-free for a time
// horizon, given neighbours that share the avoidance effort and static obstacles
// that do not. Written here because no Debian package provides it.
#include <span>
#include <vector>

#include "hrlnav/geometry/pose.hpp"

namespace hrlnav {

/// A disc-shaped neighbour. responsibility is the share of the avoidance this agent
/// takes: 0.5 for another ORCA agent, 1.0 for one that will not react (the robot).
struct OrcaNeighbour {
  Vec2 position;
  Vec2 velocity;
  double radius = 0.0;
  double responsibility = 0.5;
};

/// A static disc (part of a wall).
struct OrcaObstacle {
  Vec2 position;
  double radius = 0.0;
};

struct OrcaParams {
  double time_horizon = 3.0;           ///< s, for neighbours
  double obstacle_time_horizon = 1.0;  ///< s, for static obstacles
  double dt = 0.2;                     ///< s, the simulation step (used when already overlapping)
};

/// A half-plane of permitted velocities: those to the left of `direction` through `point`.
struct OrcaLine {
  Vec2 point;
  Vec2 direction;
};

/// The ORCA velocity for an agent at `position` moving at `velocity`.
Vec2 orca_velocity(Vec2 position, Vec2 velocity, double radius, Vec2 preferred, double max_speed,
                   std::span<const OrcaNeighbour> neighbours, std::span<const OrcaObstacle> obstacles,
                   const OrcaParams& params);

/// The velocity-obstacle half-plane for one neighbour (exposed for tests).
OrcaLine orca_line(Vec2 relative_position, Vec2 relative_velocity, Vec2 velocity, double combined_radius,
                   double time_horizon, double dt, double responsibility);

}  // namespace hrlnav

#pragma once
// Moving agents in the world (pedestrians, other robots). NavEnv steps them after
// the robot and shows them to the LiDAR; the robot hitting one is a crash.
#include <memory>
#include <vector>

#include "hrlnav/core/random.hpp"
#include "hrlnav/sensor/lidar.hpp"
#include "hrlnav/sim/world.hpp"

namespace hrlnav {

class Population {
 public:
  virtual ~Population() = default;
  /// Places the agents for a new episode; `robot_start` lets them keep clear of it.
  virtual void reset(const World& world, const Pose2& robot_start, Rng& rng) = 0;
  /// Advances them by dt seconds, reacting to the robot at `robot`.
  virtual void step(const World& world, const Pose2& robot, double dt, Rng& rng) = 0;
  /// What the LiDAR sees of them now.
  virtual DynamicObstacles obstacles() const = 0;
  /// Their bodies as discs (ground truth for social metrics; never shown to agents).
  virtual std::vector<Circle> bodies() const = 0;
  /// An independent copy (each environment of a VecEnv owns its own).
  virtual std::unique_ptr<Population> clone() const = 0;
};

}  // namespace hrlnav

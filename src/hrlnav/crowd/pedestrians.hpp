#pragma once
// Pedestrians for NavEnv (PAPER.md section 3): spawned away from the robot, each
// walking an A* route of 2 m waypoints to a far goal (a new one on arrival, or back
// and forth along a scripted route), steered by a crowd model, seen by the LiDAR as
// a box or as two walking legs.
#include <memory>
#include <optional>
#include <vector>

#include "hrlnav/crowd/crowd_model.hpp"
#include "hrlnav/map/grid_planner.hpp"
#include "hrlnav/sim/population.hpp"
#include "hrlnav/sim/robot.hpp"

namespace hrlnav {

/// A pedestrian who walks start -> goal -> start ... (scenario files).
struct ScriptedPedestrian {
  Vec2 start;
  Vec2 goal;
  std::optional<double> speed;  ///< preferred speed; drawn from the range if unset
};

struct PedestrianConfig {
  int min_count = 5;  ///< random pedestrians per episode, drawn in [min, max]
  int max_count = 15;
  std::vector<ScriptedPedestrian> scripted;  ///< if not empty: exactly these, no random ones
  double min_speed = 0.0;                    ///< preferred speed ~ U[min, max] (m/s)
  double max_speed = 0.6;
  double legs_fraction = 0.5;                ///< share seen by the LiDAR as two legs instead of a box
  Rect footprint{-0.19, 0.19, -0.22, 0.22};  ///< 0.38 m deep x 0.44 m wide, in the walking frame
  double leg_radius = 0.07;
  double leg_separation = 0.2;  ///< m between the legs' centres, sideways
  double stride = 0.6;          ///< m walked per full gait cycle
  double spawn_min_robot_distance = 4.0;
  double min_goal_distance = 10.0;
  /// Share of the random people whose first route leads to where the robot starts, from at
  /// least min_goal_distance away: people walking at the robot as it sets out, as the
  /// paper's mall has them (scenario `humans.toward_robot`). Their later routes are random.
  double toward_robot_share = 0.0;
  double waypoint_spacing = 2.0;
  double waypoint_reached = 0.5;  ///< m: move on to the next waypoint within this
  double stuck_time = 8.0;        ///< s without 0.5 m of progress: pick a new route
  /// Scripted people stuck that long turn back to the other end of their route (they
  /// give way, as people do in a blocked door) instead of planning the same route
  /// again (scenario `human_turn_back_when_stuck`). Off by default: in the built-in
  /// corridor they then walk ahead of the robot the whole way (docs/CROWD.md).
  bool turn_back_when_stuck = false;
  /// m/s of random noise on the preferred velocity: breaks the symmetric jams that
  /// reciprocal avoidance can settle into (as the RVO2 examples do).
  double preferred_jitter = 0.05;
  int max_spawn_attempts = 200;
  Rect robot_body = RobotConfig{}.body;  ///< pedestrians keep clear of a disc around it
  double robot_clearance = 0.2;          ///< m people keep from that disc (ORCA alone grazes it)
  /// Hard rule on top of the crowd model, as for walls: a person never steps to where
  /// their disc would come within robot_keep_out_margin of this rectangle of the robot
  /// (its collision footprint) and slides along it instead, so a robot that stands
  /// still is never walked into. Off: people walk into a standing robot, as in our
  /// earliest results (scenario `human_keep_out_of_robot`).
  bool keep_out_of_robot = true;
  Rect robot_keep_out = RobotConfig{}.collision;
  /// m kept between a person's disc and that rectangle: three times the largest scan-noise
  /// std (PAPER.md §2), so that noise does not make a person at its edge a crash.
  double robot_keep_out_margin = 0.15;
};

class Pedestrians : public Population {
 public:
  explicit Pedestrians(PedestrianConfig config, std::unique_ptr<CrowdModel> model = std::make_unique<OrcaCrowd>());
  Pedestrians(const Pedestrians& other);

  void reset(const World& world, const Pose2& robot_start, Rng& rng) override;
  void step(const World& world, const Pose2& robot, double dt, Rng& rng) override;
  DynamicObstacles obstacles() const override { return {circles_, boxes_}; }
  std::vector<Circle> bodies() const override;
  std::unique_ptr<Population> clone() const override { return std::make_unique<Pedestrians>(*this); }

  struct Person {
    Vec2 position;
    Vec2 velocity;
    double heading = 0.0;
    double speed = 0.0;  ///< preferred
    bool legs = false;
    double gait_phase = 0.0;
    std::vector<Vec2> waypoints;
    std::size_t next_waypoint = 0;
    Vec2 route_goal;
    Vec2 home;  ///< scripted: the other end of the route
    bool scripted = false;
    double stuck_timer = 0.0;
    Vec2 stuck_anchor;
  };
  const std::vector<Person>& people() const noexcept { return people_; }
  /// Disc radius used for avoidance: the footprint's half diagonal.
  double radius() const noexcept;

 private:
  bool plan_route(Person& p, const World& world, Vec2 goal);
  bool random_route(Person& p, const World& world, Rng& rng);
  bool position_is_clear(const World& world, Vec2 p, std::size_t self) const;
  /// False if the move from `from` to `to` brings the person's disc within the margin
  /// of the robot's keep-out rectangle, or closer once there (they may always back off).
  bool keeps_out_of_robot(const Pose2& robot, Vec2 from, Vec2 to) const;
  /// `velocity` less its part towards the robot's keep-out rectangle.
  Vec2 slide_past_robot(const Pose2& robot, Vec2 at, Vec2 velocity) const;
  void update_shapes();

  PedestrianConfig config_;
  std::unique_ptr<CrowdModel> model_;
  std::vector<Person> people_;
  std::vector<Circle> circles_;
  std::vector<OrientedBox> boxes_;
  std::optional<Pose2> last_robot_;
  std::optional<GridPlanner> planner_;  ///< reused across routes while it serves the world's map
};

}  // namespace hrlnav

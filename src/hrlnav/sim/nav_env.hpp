#pragma once
// The navigation environment, gym-style: reset(seed) -> observation; step(action)
// -> observation, the six reward terms kept separate (so any weighting can be
// applied later), terminated/truncated flags and info. Defaults are the paper's.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/map/procedural_worlds.hpp"
#include "hrlnav/map/rooms_world.hpp"
#include "hrlnav/map/slam_artifacts.hpp"
#include "hrlnav/sim/population.hpp"
#include "hrlnav/sim/robot.hpp"
#include "hrlnav/sim/world.hpp"

namespace hrlnav {

enum class WorldKind { kIndoor, kOutdoor, kRooms, kMixed, kFixedMap };

struct NavEnvConfig {
  RobotConfig robot;
  LidarConfig lidar;
  double noise_std_max = 0.05;  ///< per-episode scan noise std ~ U[0, noise_std_max] (m)

  WorldKind world = WorldKind::kMixed;
  double indoor_probability = 0.5;  ///< for kMixed: indoor, else outdoor (after rooms)
  double rooms_probability = 0.0;   ///< for kMixed: an office floor of rooms (our extension; 0: the paper's mix)
  IndoorWorldConfig indoor;
  OutdoorWorldConfig outdoor;
  RoomsWorldConfig rooms;
  SlamArtifactsConfig slam;  ///< SLAM-like clutter on generated worlds (our extension; off: the paper's)
  std::shared_ptr<const OccupancyGrid> fixed_map;  ///< for kFixedMap
  CostMapConfig cost_map;

  /// Start/goal sampling (used unless `start`/`goal` are given).
  double min_goal_distance = 10.0;
  double max_goal_distance = 20.0;
  double max_path_ratio = 2.0;  ///< A* length / straight-line distance must not exceed this
  int max_sampling_attempts = 500;
  std::optional<Pose2> start;
  std::optional<Vec2> goal;

  double goal_tolerance = 0.5;
  int max_steps = 1000;
  bool end_on_crash = true;  ///< phase 1 ends episodes at a crash; phase 2 does not
  /// A crash puts the robot back where it was; when the episode goes on, that step's
  /// forward term is 0 (it did not move).
  bool restore_pose_on_crash = true;
};

/// A new random world of `kind` (kMixed: drawn with the config's probabilities).
OccupancyGrid generate_world(WorldKind kind, const NavEnvConfig& config, Rng& rng);

/// Throws std::invalid_argument unless 0 <= min_distance < max_distance (finite).
void check_goal_distance_range(double min_distance, double max_distance);

/// A box-shaped space component, gym-style.
struct BoxSpace {
  std::string name;
  std::vector<int> shape;
  std::vector<double> low;
  std::vector<double> high;
};

struct Observation {
  std::vector<float> scan;   ///< ranges (m), lidar.rays of them, noise included
  Twist velocity;            ///< the last command applied
  double goal_distance = 0;  ///< m, from the base origin
  double goal_angle = 0;     ///< rad, goal bearing in the robot frame, [-pi, pi)
};

/// Sets the observation's goal (distance, bearing) to `target` as seen from `pose`.
void aim_at(Observation& observation, const Pose2& pose, Vec2 target);

/// The per-step reward terms of the paper, unweighted.
struct RewardTerms {
  double success = 0;     ///< 1 when the goal is reached
  double crash = 0;       ///< 1 on a crash
  double progress = 0;    ///< decrease of the goal distance (m)
  double forward = 0;     ///< applied linear velocity (m/s)
  double rotation = 0;    ///< squared applied angular velocity
  double discomfort = 0;  ///< in [0, 1]: how deep the scan reaches into the discomfort zone
};

struct StepInfo {
  double distance_to_goal = 0;
  bool success = false;
  bool crash = false;
  /// The crash was (in part) a pedestrian: a ray inside the collision footprint hit one
  /// (false for a crash against the map alone).
  bool crash_with_pedestrian = false;
  bool discomfort = false;
  bool action_clipped = false;
  int step = 0;
};

struct StepResult {
  Observation observation;
  RewardTerms terms;
  bool terminated = false;  ///< goal reached, or crash with end_on_crash
  bool truncated = false;   ///< step limit reached
  StepInfo info;
};

class NavEnv {
 public:
  explicit NavEnv(NavEnvConfig config, std::unique_ptr<Population> population = nullptr);
  NavEnv(const NavEnv& other);
  NavEnv& operator=(const NavEnv&) = delete;
  NavEnv(NavEnv&&) noexcept = default;
  NavEnv& operator=(NavEnv&&) noexcept = default;
  ~NavEnv();

  /// Starts a new episode; everything random in it derives from `seed`.
  Observation reset(std::uint64_t seed);
  /// Goal distances for the episodes sampled from now on (a training curriculum
  /// narrows them); the same checks as the config's, std::invalid_argument if bad.
  void set_goal_distance_range(double min_distance, double max_distance);
  /// Applies a velocity command for one control period. Out-of-range commands are
  /// clipped (and counted); NaN/inf throws std::invalid_argument.
  StepResult step(const Twist& action);

  std::vector<BoxSpace> observation_space() const;
  BoxSpace action_space() const;

  const NavEnvConfig& config() const noexcept { return config_; }
  const World& world() const;
  const Pose2& pose() const noexcept { return pose_; }
  Vec2 goal() const noexcept { return goal_; }
  const Observation& observation() const noexcept { return observation_; }
  const std::vector<Vec2>& trail() const noexcept { return trail_; }
  /// The A* route from start to goal found when the episode was sampled.
  const std::vector<Vec2>& reference_path() const noexcept { return reference_path_; }
  const Lidar& lidar() const noexcept { return lidar_; }
  const std::vector<float>& collision_thresholds() const noexcept { return collision_thr_; }
  const std::vector<float>& discomfort_thresholds() const noexcept { return discomfort_thr_; }
  const Population* population() const noexcept { return population_.get(); }
  double noise_std() const noexcept { return noise_std_; }
  int steps() const noexcept { return steps_; }
  std::uint64_t clipped_actions() const noexcept { return clipped_actions_; }
  bool episode_over() const noexcept { return done_; }

 private:
  void build_world();
  /// Why random starts and goals were turned down, for the error when none is found.
  struct StartGoalRejections {
    std::size_t free_cells = 0;
    int attempts = 0;
    int start_too_close = 0;
    int no_goal_in_range = 0;
    int no_short_path = 0;
    std::string describe(const NavEnvConfig& c) const;
  };
  bool sample_start_goal(StartGoalRejections& why);
  void sense(Observation& obs);
  /// Whether a ray of `scan` (sensed at the current pose) inside the collision
  /// footprint hit a pedestrian rather than the map.
  bool pedestrian_inside_footprint(const std::vector<float>& scan) const;
  void fill_goal(Observation& obs) const;

  NavEnvConfig config_;
  Lidar lidar_;
  std::vector<float> collision_thr_;
  std::vector<float> discomfort_thr_;
  std::unique_ptr<Population> population_;
  std::shared_ptr<const World> world_;
  Rng rng_;

  Pose2 pose_;
  Vec2 goal_;
  Twist last_action_;
  double noise_std_ = 0.0;
  int steps_ = 0;
  bool done_ = true;
  std::uint64_t clipped_actions_ = 0;
  Observation observation_;
  std::vector<Vec2> trail_;
  std::vector<Vec2> reference_path_;
};

}  // namespace hrlnav

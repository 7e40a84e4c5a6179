#pragma once
// What a memoryless high level cannot know: where the robot was some steps ago, and so
// whether it is driving a loop. TravelMemory gives it, for each lag L, the robot's pose
// L steps ago seen from where it is now, dead-reckoned from the velocity in each
// observation with the robot's own motion model — what a real robot's odometry gives,
// and the same in training and deployment. Goal-free, so hindsight relabelling leaves
// these inputs as they are. Our extension (the paper's high level sees what its low
// level sees); what it did: docs/experiments/2026-12-25-a-high-level-that-remembers.md.
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/sim/nav_env.hpp"
#include "hrlnav/sim/robot.hpp"

namespace hrlnav {

struct TravelMemoryConfig {
  /// Steps back, ascending, each in [1, kMaxLag]; empty: no memory.
  std::vector<int> lags;
  /// The motion model (dt, rotation centre) and the top speed that scales the features.
  RobotConfig robot;

  static constexpr int kMaxLag = 10'000;
  int features() const noexcept { return 2 * static_cast<int>(lags.size()); }
  /// Throws std::invalid_argument naming the rule a bad lag list breaks.
  void validate() const;
};

/// As a policy file's info records it ({"lags", "dt", "rotation_center_offset", "v_max"}),
/// and back (InputError naming `source` and the field).
nlohmann::json to_json(const TravelMemoryConfig& config);
TravelMemoryConfig travel_memory_from_json(const nlohmann::json& j, const std::string& source);

class TravelMemory {
 public:
  explicit TravelMemory(TravelMemoryConfig config);

  const TravelMemoryConfig& config() const noexcept { return config_; }
  /// Forgets the episode: the next observe() is its first.
  void reset();
  /// Takes one step's observation (the first of an episode places the robot at the
  /// origin; every later one moves it by the observation's velocity over one period)
  /// and writes, per lag, the pose that many steps ago (the episode's start while the
  /// episode is shorter) in the robot's frame, x then y, divided by the farthest the
  /// robot can drive in that time and halved: [-0.5, 0.5], as the other inputs.
  void observe(const Observation& observation, std::span<float> out);

  /// The episode so far, less its newest step: restoring it and observing the same
  /// observation again leaves the memory as it was (a resumed run replays that step).
  nlohmann::json to_json() const;
  /// InputError naming `source` and `state.travel_memory` on a malformed state.
  void restore(const nlohmann::json& state, const std::string& source);

 private:
  void push(const Pose2& pose);

  TravelMemoryConfig config_;
  std::vector<Pose2> ring_;  ///< the last max-lag + 1 poses, oldest overwritten
  std::size_t next_ = 0;     ///< where the next pose goes
  std::size_t filled_ = 0;
  Pose2 first_{};  ///< the episode's start, for lags longer than the episode
};

}  // namespace hrlnav

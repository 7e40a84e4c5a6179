#pragma once
// A back-up recovery behind a local policy, as Nav2's BackUp behaviour: when the
// robot has stood still for a while (wedged at a door jamb with no room to turn, or
// face to face with someone in a corridor), it backs up a short way, turning towards
// the goal as it goes, and hands back. The policies' action space has no reverse
// (v >= 0, PAPER.md §2), so without it a robot that has driven its nose into a
// corner stays there. Each backing step is made only where its rollout keeps the
// collision footprint clear of the scan (the LiDAR sees all round); a robot that
// stays stuck backs up again after each further window (someone walking at it is
// given way to, half a metre at a time). With people_wait_s, a robot at rest in
// front of something that moves waits longer first: a person blocking a corridor
// walks round a robot that stands still, but follows one that backs away. The base must allow it
// (RobotConfig::reverse_max). Not part of the paper's protocol: off by default.
#include <deque>
#include <memory>
#include <string>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/agents/footprint_rollout.hpp"
#include "hrlnav/sensor/scan_change.hpp"

namespace hrlnav {

struct BackUpConfig {
  /// Stuck: the commands applied over this long moved the robot less than
  /// `stuck_distance_m` and turned it less than `stuck_turn_rad`.
  double stuck_time_s = 2.0;
  double stuck_distance_m = 0.05;
  double stuck_turn_rad = 0.1;
  double speed = 0.2;       ///< m/s backwards (at most the robot's reverse_max)
  double distance_m = 0.5;  ///< how far to back up each time
  /// While backing, turn towards the goal at up to this rate, so that the robot faces
  /// its way when it hands back; where that does not keep clear, straight back, and
  /// then turning the other way at this rate (wedged in a door by one corner).
  double turn_rate = 0.3;
  /// A backing step is made only while its rollout keeps the collision footprint this
  /// far from every scan point (or, already closer, gets no closer).
  double margin_m = 0.1;
  double horizon_s = 1.0;     ///< how long each backing command is rolled out
  double scan_range_m = 3.0;  ///< scan points farther than this are ignored
  /// Where something moved in front of the robot since it came to rest (someone
  /// walking, not a door jamb), it backs up only after standing this long in all
  /// (at least stuck_time_s), which gives them time to walk round it. 0: off.
  double people_wait_s = 0.0;
  ScanChangeConfig people{};  ///< what counts as something moving in front
};

/// Throws std::invalid_argument naming the field if a value is out of range.
void validate(const BackUpConfig& config);

/// Any agent with a back-up recovery. The wrapped agent is asked at every step (its
/// state and explanation follow the episode); its command is replaced while backing.
/// Throws std::invalid_argument if the robot of `context` may not back up at
/// `config.speed` (RobotConfig::reverse_max).
class BackUpRecoveryAgent : public AgentLayer {
 public:
  BackUpRecoveryAgent(std::unique_ptr<Agent> agent, const BackUpConfig& config, const AgentContext& context);

  void reset(std::uint64_t seed) override;
  Twist act(const Observation& observation) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<BackUpRecoveryAgent>(*this); }

  /// Times since reset() it found the robot stuck and began a back-up (also where no
  /// step could be backed: no room behind either).
  int recoveries() const noexcept { return recoveries_; }
  int backing_steps() const noexcept { return steps_; }  ///< steps spent backing since reset()
  bool backing() const noexcept { return backing_; }     ///< whether the last act() backed up
  /// Times since reset() it stood longer than stuck_time_s before backing up, because
  /// something moved in front of it.
  int people_waits() const noexcept { return people_waits_; }
  const BackUpConfig& config() const noexcept { return config_; }
  LayerReport report() const override;

 private:
  std::size_t window(double seconds) const;  ///< steps in that many seconds
  /// Whether the commands applied over the last `steps` left the robot where it was.
  bool stuck(std::size_t steps) const;
  /// Follows the robot at rest: a new reference scan whenever it has moved or
  /// turned more than stuck_distance_m / stuck_turn_rad since the last one.
  void watch(const Observation& observation);

  BackUpConfig config_;
  RobotConfig robot_;
  FootprintRollout rollout_;
  ScanChangeDetector people_;
  double rest_moved_m_ = 0.0;   ///< distance driven since the reference scan
  Pose2 rest_pose_;             ///< where the robot is now in the frame of that scan
  bool someone_moved_ = false;  ///< something moved in front since then
  bool waiting_ = false;        ///< stuck for stuck_time_s, waiting for them
  std::deque<Twist> applied_;   ///< the last commands applied, newest last
  double left_m_ = 0.0;         ///< distance still to back up in this recovery
  bool backing_ = false;
  int recoveries_ = 0;
  int steps_ = 0;
  int people_waits_ = 0;
};

}  // namespace hrlnav

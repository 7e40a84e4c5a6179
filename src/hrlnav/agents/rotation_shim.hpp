#pragma once
// A rotation shim in front of a local policy, as Nav2's RotationShimController: when
// the goal (or a route's waypoint) lies far to the side or behind, the robot first
// turns in place towards it and hands over to the policy once it roughly faces it.
// Learned policies here drive well towards a goal ahead but, with one behind them in
// a tight room, often stand or carry straight on; a differential drive can simply
// turn. The turn is only made while its rollout keeps the collision footprint clear
// of the scan; otherwise the policy drives. Not part of the paper's protocol: off by default.
#include <memory>
#include <string>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/agents/footprint_rollout.hpp"

namespace hrlnav {

struct RotationShimConfig {
  double start_angle_rad = 1.0;  ///< turn in place when the goal's bearing is beyond this
  double stop_angle_rad = 0.3;   ///< and hand back to the policy once it is within this
  /// Also turn (beyond stop_angle_rad) while the policy's own command would come
  /// within the margin: a robot stopped at a door jamb faces the door again.
  bool turn_when_blocked = true;
  double turn_rate = 0.5;  ///< rad/s of the turn (clipped to the robot's limit)
  /// The turn is made only while its rollout keeps the collision footprint this far
  /// from every scan point (or, already closer, gets no closer).
  double margin_m = 0.1;
  double horizon_s = 1.0;            ///< how long the turn is rolled out
  double min_goal_distance_m = 0.5;  ///< nearer than this the bearing is left to the policy
  double scan_range_m = 3.0;         ///< scan points farther than this are ignored
};

/// Throws std::invalid_argument naming the field if a value is out of range.
void validate(const RotationShimConfig& config);

/// Any agent with a rotation shim. The wrapped agent is asked at every step (so
/// its state and explanation follow the episode) and its command is replaced while
/// the shim turns; `turns()` counts those steps since reset().
class RotationShimAgent : public AgentLayer {
 public:
  RotationShimAgent(std::unique_ptr<Agent> agent, const RotationShimConfig& config, const AgentContext& context);

  void reset(std::uint64_t seed) override;
  Twist act(const Observation& observation) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<RotationShimAgent>(*this); }

  int turns() const noexcept { return turns_; }
  bool turning() const noexcept { return turning_; }  ///< whether the last act() turned in place
  const RotationShimConfig& config() const noexcept { return config_; }
  LayerReport report() const override;

 private:
  RotationShimConfig config_;
  RobotConfig robot_;
  FootprintRollout rollout_;
  bool engaged_ = false;  ///< between passing start_angle and coming within stop_angle
  bool turning_ = false;
  int turns_ = 0;
};

}  // namespace hrlnav

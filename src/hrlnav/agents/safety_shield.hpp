#pragma once
// A safety shield between a policy and the motors, in the spirit of Nav2's
// collision monitor: every command is rolled out for a short horizon against the
// current scan; one that would bring the collision footprint closer than a margin to
// a scan point is replaced by the nearest command that does not (minimal
// intervention), and by a stop when none does. A learned policy can then be trusted
// not to drive into what its sensor sees. Not part of the paper's protocol: off by
// default everywhere, and the evaluation records how often it stepped in.
#include <memory>
#include <string>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/agents/footprint_rollout.hpp"

namespace hrlnav {

struct SafetyShieldConfig {
  double horizon_s = 1.0;  ///< how long each command is rolled out
  /// Clearance kept around the collision footprint: four times the largest sensor
  /// noise (std 0.05 m), or a robot waiting beside a wall "crashes" on a noisy ray.
  double margin_m = 0.2;
  double scan_range_m = 3.0;  ///< scan points farther than this are ignored
  int v_samples = 5;          ///< alternatives: speeds 0 .. the proposed one
  int w_samples = 13;         ///< and turn rates over [-w_max, w_max] (odd: 0 included)
  /// > 0: the margin grows to this many times the range noise read off the scans
  /// (estimate_range_noise, averaged over the episode) where that is more than
  /// margin_m: a noisy sensor's rays reach into the footprint sooner. 0: margin_m alone.
  double noise_margin_factor = 0.0;
};

/// Throws std::invalid_argument naming the field if a value is out of range.
void validate(const SafetyShieldConfig& config);

class SafetyShield {
 public:
  SafetyShield(const SafetyShieldConfig& config, const RobotConfig& robot, const LidarConfig& lidar);

  /// `proposal` itself if it is safe on `scan`, else the safe command nearest to it
  /// (in speed and turn rate, each relative to its limit); a stop if none is.
  /// A command is safe if its rollout keeps the margin, or, where the robot is
  /// already closer than that, does not get any closer.
  Twist filter(const std::vector<float>& scan, const Twist& proposal);
  /// Whether the last filter() changed the command.
  bool intervened() const noexcept { return intervened_; }
  /// The margin the last filter() kept: margin_m, or more on a noisy sensor.
  double margin() const noexcept;
  /// Forgets the noise seen so far (a new episode, maybe a new sensor).
  void reset() noexcept;
  const SafetyShieldConfig& config() const noexcept { return config_; }

 private:
  bool safe(const Twist& cmd, double required) const;

  SafetyShieldConfig config_;
  RobotConfig robot_;
  FootprintRollout rollout_;
  bool intervened_ = false;
  double noise_sum_ = 0.0;  ///< of the per-scan noise estimates
  int noise_scans_ = 0;
};

/// Any agent with a SafetyShield on its commands. Its explanation is the wrapped
/// agent's; `interventions()` counts the commands changed since reset().
class ShieldedAgent : public AgentLayer {
 public:
  ShieldedAgent(std::unique_ptr<Agent> agent, const SafetyShieldConfig& config, const AgentContext& context);

  void reset(std::uint64_t seed) override;
  Twist act(const Observation& observation) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<ShieldedAgent>(*this); }

  int interventions() const noexcept { return interventions_; }
  bool last_intervened() const noexcept { return shield_.intervened(); }  ///< in the last act()
  const SafetyShieldConfig& config() const noexcept { return shield_.config(); }
  LayerReport report() const override;

 private:
  SafetyShield shield_;
  int interventions_ = 0;
};

}  // namespace hrlnav

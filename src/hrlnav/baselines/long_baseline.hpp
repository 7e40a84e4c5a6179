#pragma once
// LONG (Long et al. 2018, PAPER.md §6). Inputs: the last 3 scans stacked as channels,
// the goal in polar coordinates and the last command, encoded as phase 1 encodes them
// (PAPER.md §4). Reward, the sum of three terms: +15 on arrival, else 2.5 x the
// progress towards the goal; -15 on a collision; -0.1 |w| while turning faster than
// 0.7 rad/s. Their robots turn at up to 1 rad/s; ours at w_max (0.64 rad/s), which never
// exceeds 0.7, so the threshold is kept as Long's share of the turn-rate limit
// (0.7 w_max; docs/PAPER.md says so).
#include <vector>

#include "hrlnav/baselines/baseline_method.hpp"
#include "hrlnav/baselines/scan_history.hpp"
#include "hrlnav/learn/policy.hpp"

namespace hrlnav {

struct LongReward {
  double arrival = 15.0;
  double collision = 15.0;                ///< paid as a penalty
  double progress = 2.5;                  ///< per metre of goal distance gained
  double rotation = 0.1;                  ///< per rad/s of |w| above the threshold
  double rotation_threshold_share = 0.7;  ///< of the robot's w_max
};

/// The reward of one step; `w_max` is the robot's turn-rate limit (rad/s).
double long_reward(const LongReward& reward, const StepResult& step, double w_max);

struct LongSettings {
  ObservationEncoding encoding;
  int frames = 3;  ///< consecutive scans (Long et al.: 3)
  LongReward reward;
};

/// The scan history and the newest observation's features.
class LongInputs : public BaselineInputs {
 public:
  LongInputs(const LongSettings& settings, int rays);
  std::unique_ptr<BaselineInputs> clone() const override { return std::make_unique<LongInputs>(*this); }
  void begin(const Observation& obs) override;
  void observe(const Observation& obs) override;
  void write(std::span<float> signal, std::span<float> features) const override;

 private:
  ObservationEncoding encoding_;
  ScanHistory history_;
  std::vector<float> scan_;
  Observation last_;
};

class LongMethod : public BaselineMethod {
 public:
  explicit LongMethod(LongSettings settings) : settings_(std::move(settings)) {}
  std::string name() const override { return "long"; }
  learn::ObservationShape shape(int rays) const override;
  std::unique_ptr<BaselineInputs> inputs(int rays) const override;
  std::unique_ptr<BaselineReward> reward(const NavEnvConfig& env) const override;
  nlohmann::json policy_info() const override;
  const LongSettings& settings() const noexcept { return settings_; }

  /// The method a LONG policy file was trained with (reward at its defaults); InputError
  /// naming the file and field unless it is one, for a LiDAR of `rays` rays.
  static LongMethod of(const learn::Policy& policy, int rays);

 private:
  LongSettings settings_;
};

}  // namespace hrlnav

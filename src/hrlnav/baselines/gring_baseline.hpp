#pragma once
// GRING (Guldenring et al. 2020, "Learning local planners for human-aware navigation in
// indoor environments"; PAPER.md §6), as their reference code has it (the "raw data"
// representation with continuous actions, reward function 2 of the dynamic setup):
// the scan in metres and the next waypoint (x, y) in the robot frame (its distance
// clipped as the encoding's goal distance), both rounded to 5 cm; the Long et al. network over them; and a reward of
//   +10 at the goal; 4.5 x the approach to the waypoint, 5.5 x any withdrawal from it
//   (nothing while within 0.2 m of an obstacle); -15 for a collision with the map,
//   -7 with a person or for a person within 0.85 m (forgiven once the robot has stood
//   still for 0.8 s: it is then the person who comes close); -0.001 a step for standing
//   still, -0.01 for turning on the spot.
// Their waypoints come from a global plan; under the paper's protocol no method has a
// planner, so the waypoint is the goal, in training and in deployment (docs/PAPER.md).
#include "hrlnav/baselines/baseline_method.hpp"
#include "hrlnav/learn/policy.hpp"

namespace hrlnav {

struct GringReward {
  double goal = 10.0;
  double approach = 4.5;            ///< per metre towards the waypoint
  double withdrawal = 5.5;          ///< per metre away from it (a penalty)
  double obstacle_margin = 0.2;     ///< m beyond the footprint within which approach pays nothing
  double collision = 15.0;          ///< with the map (a penalty)
  double pedestrian = 7.0;          ///< a person hit or within pedestrian_radius (a penalty)
  double pedestrian_radius = 0.85;  ///< m from the robot's base origin to the person's body
  double still_forgiveness_s = 0.8;
  double standing = 0.001;        ///< per step standing still (a penalty)
  double turning_on_spot = 0.01;  ///< per step turning without driving (a penalty)
};

struct GringSettings {
  ObservationEncoding encoding;  ///< scan clip and the action-to-command mapping (no scaling: metres)
  double resolution = 0.05;      ///< m, the inputs' rounding
  GringReward reward;
};

/// The scan (metres, clipped, rounded) and the waypoint (x, y).
class GringInputs : public BaselineInputs {
 public:
  explicit GringInputs(const GringSettings& settings) : settings_(settings) {}
  std::unique_ptr<BaselineInputs> clone() const override { return std::make_unique<GringInputs>(*this); }
  void begin(const Observation& obs) override { last_ = obs; }
  void observe(const Observation& obs) override { last_ = obs; }
  void write(std::span<float> signal, std::span<float> features) const override;

 private:
  GringSettings settings_;
  Observation last_;
};

/// GRING's reward for one robot over an episode.
class GringRewardState : public BaselineReward {
 public:
  GringRewardState(const GringReward& reward, double dt) : reward_(reward), dt_(dt) {}
  std::unique_ptr<BaselineReward> clone() const override { return std::make_unique<GringRewardState>(*this); }
  void begin(const Observation&) override { still_s_ = 0.0; }
  double reward(const StepResult& step, const NavEnv* env) override;

 private:
  GringReward reward_;
  double dt_;
  double still_s_ = 0.0;
};

class GringMethod : public BaselineMethod {
 public:
  static constexpr int kFeatures = 2;  ///< the waypoint (x, y)
  explicit GringMethod(GringSettings settings) : settings_(std::move(settings)) {}
  std::string name() const override { return "gring"; }
  learn::ObservationShape shape(int rays) const override { return {rays, kFeatures, 1}; }
  std::unique_ptr<BaselineInputs> inputs(int) const override { return std::make_unique<GringInputs>(settings_); }
  std::unique_ptr<BaselineReward> reward(const NavEnvConfig& env) const override {
    return std::make_unique<GringRewardState>(settings_.reward, env.robot.dt);
  }
  nlohmann::json policy_info() const override;
  const GringSettings& settings() const noexcept { return settings_; }

  /// As LongMethod::of, for GRING's files.
  static GringMethod of(const learn::Policy& policy, int rays);

 private:
  GringSettings settings_;
};

}  // namespace hrlnav

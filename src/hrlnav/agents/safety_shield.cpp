#include "hrlnav/agents/safety_shield.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hrlnav/sensor/scan_noise.hpp"

namespace hrlnav {

void validate(const SafetyShieldConfig& c) {
  auto fail = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("safety shield: " + field + " " + why);
  };
  if (!(c.horizon_s > 0.0) || !std::isfinite(c.horizon_s)) fail("horizon_s", "must be a positive number of seconds");
  if (!(c.margin_m >= 0.0) || !std::isfinite(c.margin_m)) fail("margin_m", "must be a non-negative number of metres");
  if (!(c.scan_range_m > 0.0) || !std::isfinite(c.scan_range_m)) {
    fail("scan_range_m", "must be a positive number of metres");
  }
  if (c.v_samples < 2) fail("v_samples", "must be at least 2 (the stop and the proposed speed)");
  if (c.w_samples < 1 || c.w_samples % 2 == 0) fail("w_samples", "must be odd and positive (so that 0 is sampled)");
  if (!(c.noise_margin_factor >= 0.0) || !std::isfinite(c.noise_margin_factor)) {
    fail("noise_margin_factor", "must be a non-negative number (0: off)");
  }
}

SafetyShield::SafetyShield(const SafetyShieldConfig& config, const RobotConfig& robot, const LidarConfig& lidar)
    : config_(config), robot_(robot), rollout_(robot, lidar) {
  validate(config_);
}

bool SafetyShield::safe(const Twist& cmd, double required) const {
  return rollout_.keeps_clear(cmd, config_.horizon_s, robot_.dt, robot_.collision, required);
}

double SafetyShield::margin() const noexcept {
  if (noise_scans_ == 0) return config_.margin_m;
  return std::max(config_.margin_m, config_.noise_margin_factor * noise_sum_ / noise_scans_);
}

void SafetyShield::reset() noexcept {
  noise_sum_ = 0.0;
  noise_scans_ = 0;
  intervened_ = false;
}

Twist SafetyShield::filter(const std::vector<float>& scan, const Twist& proposal) {
  if (config_.noise_margin_factor > 0.0) {
    if (const auto noise = estimate_range_noise(scan, config_.scan_range_m)) {
      noise_sum_ += *noise;
      ++noise_scans_;
    }
  }
  rollout_.set_scan(scan, config_.scan_range_m);
  // Where the robot is already inside the margin (a narrow door), it may go on as
  // long as it gets no closer; otherwise it keeps the margin.
  const double required = rollout_.required_clearance(robot_.collision, margin());
  intervened_ = false;
  if (safe(proposal, required)) return proposal;
  intervened_ = true;
  auto cost = [&](const Twist& t) {
    const double dv = (t.v - proposal.v) / robot_.v_max;
    const double dw = (t.w - proposal.w) / robot_.w_max;
    return dv * dv + dw * dw;
  };
  // The stop needs no check (standing still never hits what stands still); the
  // nearest of the other safe commands replaces it if it is nearer.
  Twist best{0.0, 0.0};
  double best_cost = cost(best);
  const double v_top = std::max(proposal.v, 0.0);
  const double w_step = config_.w_samples == 1 ? 0.0 : 2.0 * robot_.w_max / (config_.w_samples - 1);
  for (int iv = 0; iv < config_.v_samples; ++iv) {
    const double v = v_top * iv / (config_.v_samples - 1);
    // The proposed turn rate first, then a grid over the limits (0 included).
    for (int iw = -1; iw < config_.w_samples; ++iw) {
      const Twist candidate{v, iw < 0 ? proposal.w : (config_.w_samples == 1 ? 0.0 : -robot_.w_max + w_step * iw)};
      const double c = cost(candidate);
      if (c < best_cost && safe(candidate, required)) {
        best_cost = c;
        best = candidate;
      }
    }
  }
  return best;
}

ShieldedAgent::ShieldedAgent(std::unique_ptr<Agent> agent, const SafetyShieldConfig& config,
                             const AgentContext& context)
    : AgentLayer(std::move(agent), "ShieldedAgent"), shield_(config, context.robot, context.lidar) {}

void ShieldedAgent::reset(std::uint64_t seed) {
  inner().reset(seed);
  shield_.reset();
  interventions_ = 0;
}

Twist ShieldedAgent::act(const Observation& observation) {
  const Twist cmd = shield_.filter(observation.scan, inner().act(observation));
  interventions_ += shield_.intervened() ? 1 : 0;
  return cmd;
}

LayerReport ShieldedAgent::report() const {
  const SafetyShieldConfig& c = config();
  // A margin that grows with the sensor noise is a different shield: labelled apart.
  return {"safety_shield",
          c.noise_margin_factor > 0.0 ? "+shield+noise" : "+shield",
          {{"horizon_s", c.horizon_s}, {"margin_m", c.margin_m}, {"noise_margin_factor", c.noise_margin_factor}},
          {{"shield_interventions", "intervention_rate", true, interventions_}}};
}

}  // namespace hrlnav

#include "hrlnav/baselines/gring_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hrlnav/core/error.hpp"
#include "hrlnav/skills/skill_agent.hpp"

namespace hrlnav {

namespace {

float rounded(double value, double resolution) {
  return static_cast<float>(std::round(value / resolution) * resolution);
}

/// Whether any ray ends within `margin` of the collision footprint.
bool near_obstacle(const NavEnv& env, double margin) {
  const std::vector<float>& scan = env.observation().scan;
  const std::vector<float>& threshold = env.collision_thresholds();
  for (std::size_t i = 0; i < scan.size() && i < threshold.size(); ++i) {
    if (scan[i] < threshold[i] + margin) return true;
  }
  return false;
}

/// Distance from the robot's base origin to the nearest person's body (infinity: none).
double nearest_person(const NavEnv& env) {
  double gap = std::numeric_limits<double>::infinity();
  if (const Population* people = env.population()) {
    for (const Circle& body : people->bodies()) {
      gap = std::min(gap, distance(env.pose().position(), body.center) - body.radius);
    }
  }
  return gap;
}

}  // namespace

void GringInputs::write(std::span<float> signal, std::span<float> features) const {
  const double clip = settings_.encoding.scan_clip;
  for (std::size_t i = 0; i < signal.size() && i < last_.scan.size(); ++i) {
    signal[i] = rounded(std::min(static_cast<double>(last_.scan[i]), clip), settings_.resolution);
  }
  // A goal beyond the encoding's clip (the training worlds' farthest) reads as that far, in
  // its direction: unclipped, the real maps' 36-73 m goals were inputs training never saw.
  const double reach = std::min(last_.goal_distance, settings_.encoding.goal_distance_limit());
  features[0] = rounded(reach * std::cos(last_.goal_angle), settings_.resolution);
  features[1] = rounded(reach * std::sin(last_.goal_angle), settings_.resolution);
}

double GringRewardState::reward(const StepResult& step, const NavEnv* env) {
  const GringReward& r = reward_;
  const Twist applied = step.observation.velocity;
  const bool stopped = std::abs(applied.v) < 1e-3;
  double standing = 0.0;
  if (stopped && std::abs(applied.w) < 1e-3) {
    standing = -r.standing;
    still_s_ += dt_;
  } else {
    still_s_ = 0.0;
    if (stopped) standing = -r.turning_on_spot;
  }
  const double progress = step.terms.progress;
  double approach = progress >= 0.0 ? r.approach * progress : r.withdrawal * progress;
  if (env != nullptr && near_obstacle(*env, r.obstacle_margin)) approach = 0.0;
  double obstacle = 0.0;
  if (step.info.crash) {
    obstacle = step.info.crash_with_pedestrian ? -r.pedestrian : -r.collision;
  } else if (env != nullptr && still_s_ < r.still_forgiveness_s && nearest_person(*env) < r.pedestrian_radius) {
    obstacle = -r.pedestrian;
  }
  const double goal = step.info.success ? r.goal : 0.0;
  return approach + obstacle + goal + standing;
}

nlohmann::json GringMethod::policy_info() const {
  nlohmann::json info = skill_policy_info(settings_.encoding);
  info.erase("skill_names");
  info["kind"] = name();
  info["resolution"] = settings_.resolution;
  return info;
}

GringMethod GringMethod::of(const learn::Policy& policy, int rays) {
  const nlohmann::json& info = policy.info();
  const std::string& source = policy.source();
  GringSettings settings;
  settings.encoding = encoding_from_policy_info(info, source);
  if (!info.contains("resolution") || !info.at("resolution").is_number() ||
      !(info.at("resolution").get<double>() > 0.0 && info.at("resolution").get<double>() <= 1.0)) {
    throw InputError(source, "info.resolution", "missing or not in (0, 1] m");
  }
  settings.resolution = info.at("resolution").get<double>();
  const learn::ObservationShape shape = policy.observation();
  if (shape.signal_channels != 1 || shape.signal_length != rays) {
    throw InputError(source, "signal_length",
                     "the network takes " + std::to_string(shape.signal_channels) + " x " +
                         std::to_string(shape.signal_length) + " values, this LiDAR gives one scan of " +
                         std::to_string(rays));
  }
  if (shape.feature_dim != kFeatures || policy.action_dim() != 2) {
    throw InputError(source, "header", "expects 2 features and 2 actions");
  }
  return GringMethod(settings);
}

}  // namespace hrlnav

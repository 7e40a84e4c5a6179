#include "hrlnav/baselines/long_baseline.hpp"

#include <cmath>

#include "hrlnav/core/error.hpp"
#include "hrlnav/skills/skill_agent.hpp"

namespace hrlnav {

namespace {

constexpr int kMaxFrames = 16;

class LongRewardState : public BaselineReward {
 public:
  LongRewardState(LongReward reward, double w_max) : reward_(reward), w_max_(w_max) {}
  std::unique_ptr<BaselineReward> clone() const override { return std::make_unique<LongRewardState>(*this); }
  void begin(const Observation&) override {}
  double reward(const StepResult& step, const NavEnv*) override { return long_reward(reward_, step, w_max_); }

 private:
  LongReward reward_;
  double w_max_;
};

}  // namespace

double long_reward(const LongReward& r, const StepResult& step, double w_max) {
  // r = r_g + r_c + r_w: arrival or progress, collision, turning.
  const double goal = step.terms.success > 0.0 ? r.arrival : r.progress * step.terms.progress;
  const double collision = step.terms.crash > 0.0 ? -r.collision : 0.0;
  const double turn_rate = std::sqrt(step.terms.rotation);  // the term is w^2 of the applied command
  const double turning = turn_rate > r.rotation_threshold_share * w_max ? -r.rotation * turn_rate : 0.0;
  return goal + collision + turning;
}

LongInputs::LongInputs(const LongSettings& settings, int rays)
    : encoding_(settings.encoding), history_(settings.frames, rays), scan_(static_cast<std::size_t>(rays)) {}

void LongInputs::begin(const Observation& obs) {
  encoding_.encode_scan(obs, scan_);
  history_.reset(scan_);
  last_ = obs;
}

void LongInputs::observe(const Observation& obs) {
  encoding_.encode_scan(obs, scan_);
  history_.push(scan_);
  last_ = obs;
}

void LongInputs::write(std::span<float> signal, std::span<float> features) const {
  history_.write(signal);
  encoding_.encode_features(last_, std::nullopt, features);
}

learn::ObservationShape LongMethod::shape(int rays) const {
  return {rays, ObservationEncoding::kBaseFeatures, settings_.frames};
}

std::unique_ptr<BaselineInputs> LongMethod::inputs(int rays) const {
  return std::make_unique<LongInputs>(settings_, rays);
}

std::unique_ptr<BaselineReward> LongMethod::reward(const NavEnvConfig& env) const {
  return std::make_unique<LongRewardState>(settings_.reward, env.robot.w_max);
}

nlohmann::json LongMethod::policy_info() const {
  nlohmann::json info = skill_policy_info(settings_.encoding);
  info.erase("skill_names");
  info["kind"] = name();
  info["frames"] = settings_.frames;
  return info;
}

LongMethod LongMethod::of(const learn::Policy& policy, int rays) {
  const nlohmann::json& info = policy.info();
  const std::string& source = policy.source();
  LongSettings settings;
  settings.encoding = encoding_from_policy_info(info, source);
  if (!info.contains("frames") || !info.at("frames").is_number_integer() || info.at("frames").get<int>() < 1 ||
      info.at("frames").get<int>() > kMaxFrames) {
    throw InputError(source, "info.frames", "missing or not an integer in 1-" + std::to_string(kMaxFrames));
  }
  settings.frames = info.at("frames").get<int>();
  const learn::ObservationShape shape = policy.observation();
  if (shape.signal_channels != settings.frames) {
    throw InputError(source, "signal_channels",
                     "the network takes " + std::to_string(shape.signal_channels) + " scans, info.frames says " +
                         std::to_string(settings.frames));
  }
  if (shape.signal_length != rays) {
    throw InputError(
        source, "signal_length",
        "the network takes " + std::to_string(shape.signal_length) + " rays, this LiDAR has " + std::to_string(rays));
  }
  if (shape.feature_dim != ObservationEncoding::kBaseFeatures || policy.action_dim() != 2) {
    throw InputError(source, "header", "expects 4 features and 2 actions");
  }
  return LongMethod(settings);
}

}  // namespace hrlnav

#include "hrlnav/hierarchy/hierarchy_trainer.hpp"

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/hierarchy/goal_relabelling.hpp"
#include "hrlnav/hierarchy/hrl_agent.hpp"
#include "hrlnav/hierarchy/travel_memory.hpp"
#include "hrlnav/skills/skill_agent.hpp"
#include "hrlnav/skills/training_loop.hpp"

namespace hrlnav {

namespace {

constexpr int kFeatures = ObservationEncoding::kBaseFeatures;

TravelMemoryConfig travel_memory_for(const TrainingConfig& config, const NavEnvConfig& env) {
  TravelMemoryConfig memory{config.travel_memory, env.robot};
  try {
    memory.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(config.source, "travel_memory", e.what());
  }
  return memory;
}

class HighLevelTask : public TrainingTask {
 public:
  HighLevelTask(const TrainingConfig& config, const NavEnvConfig& env, std::shared_ptr<const learn::Policy> low,
                std::string low_file)
      : low_(std::move(low)),
        low_file_(std::move(low_file)),
        encoding_(skill_encoding_of(*low_, env.lidar.rays)),
        crash_{config.crash_cost, crash_ends_episode_for(config, "high")},
        relabelling_(goal_relabelling(her_ratio_for(config, "high"), encoding_, env.goal_tolerance, crash_)),
        memory_(travel_memory_for(config, env)),
        memories_(static_cast<std::size_t>(config.envs), TravelMemory(memory_)),
        rays_(env.lidar.rays) {}

  std::string phase() const override { return "high"; }
  const ObservationEncoding& encoding() const override { return encoding_; }
  int feature_dim() const override { return kFeatures + memory_.features(); }
  int action_dim() const override { return 5; }
  int achieved_dim() const override { return 3; }
  void begin_episode(int env, Rng&) override { memory(env).reset(); }
  nlohmann::json episode_state(int env) const override {
    return memory_.lags.empty() ? nlohmann::json(nullptr) : nlohmann::json{{"travel_memory", memory(env).to_json()}};
  }
  void restore_episode_state(int env, const nlohmann::json& state, const std::string& source) override {
    if (memory_.lags.empty()) return;
    if (!state.is_object() || !state.contains("travel_memory")) {
      throw InputError(source, "state.travel_memory", "missing (the run was saved without a travel memory)");
    }
    memory(env).restore(state.at("travel_memory"), source);
  }

  void encode(int env, const Observation& obs, const Pose2& pose, std::span<float> features,
              std::span<float> achieved) override {
    encoding_.encode_features(obs, std::nullopt, features.first(kFeatures));
    memory(env).observe(obs, features.subspan(kFeatures));
    encode_achieved_pose(pose, achieved);
  }

  std::vector<Twist> commands(const torch::Tensor& actions, const torch::Tensor& signal,
                              const torch::Tensor& features) override {
    // The low level's skill input, min-max scaled as in phase 1: w/0.2 - 0.5 = a/2.
    const torch::Tensor low_features =
        torch::cat({features.narrow(1, 0, kFeatures), actions.clamp(-1.0, 1.0) * 0.5}, 1);
    return twists_from_actions(encoding_, low_->act(signal, low_features));  // no gradients, deterministic
  }

  double reward(int, const StepResult& step) override {
    return step_reward(step.info.success, step.info.crash, crash_.cost);
  }
  bool terminal(const StepResult& step) const override { return step.info.success || (crash_.ends && step.info.crash); }
  const learn::GoalRelabelling* relabelling() const override { return &relabelling_; }
  nlohmann::json policy_info() const override { return high_policy_info(*low_, low_file_, encoding_, memory_); }

  std::unique_ptr<Agent> evaluation_agent(const std::filesystem::path& policy_file) const override {
    auto high = std::make_shared<const learn::Policy>(learn::Policy::load(policy_file));
    return std::make_unique<HrlAgent>(high, low_, "hrl:" + policy_file.string(), rays_);
  }

 private:
  std::shared_ptr<const learn::Policy> low_;
  std::string low_file_;
  ObservationEncoding encoding_;
  CrashRule crash_;
  learn::GoalRelabelling relabelling_;
  TravelMemoryConfig memory_;
  // One per environment; the distributed collector's ranks number theirs from 0 too.
  std::vector<TravelMemory> memories_;
  int rays_;

  TravelMemory& memory(int env) { return memories_.at(static_cast<std::size_t>(env)); }
  const TravelMemory& memory(int env) const { return memories_.at(static_cast<std::size_t>(env)); }
};

}  // namespace

TrainSummary train_hierarchy(const TrainingConfig& config, const Scenario& scenario,
                             const std::filesystem::path& low_policy, const TrainOptions& options) {
  auto low = std::make_shared<const learn::Policy>(learn::Policy::load(low_policy));
  if (options.resume && std::filesystem::exists(options.out / "policy.pt")) {
    const learn::Policy saved = learn::Policy::load(options.out / "policy.pt");
    (void)load_matching_low_level(saved, low_policy.string());
    const std::vector<int> saved_lags = travel_memory_of(saved).lags;
    if (saved_lags != config.travel_memory) {
      throw InputError(saved.source(), "info.travel_memory",
                       "the run remembers lags " + nlohmann::json(saved_lags).dump() + ", " + config.source +
                           " asks for " + nlohmann::json(config.travel_memory).dump());
    }
  }
  const bool crash_ends = crash_ends_episode_for(config, "high");
  if (crash_ends && config.crash_cost < 1.0) {
    throw InputError(config.source, "env.crash_cost",
                     "must be at least 1 when env.crash_ends_episode is true (a crash must cost more than a step)");
  }
  Scenario phase2 = scenario;
  // The reference: only the goal or the time limit ends an episode, a crash puts the
  // robot back where it was.
  phase2.env.end_on_crash = crash_ends;
  phase2.env.restore_pose_on_crash = !crash_ends;
  HighLevelTask task(config, phase2.env, std::move(low), std::filesystem::absolute(low_policy).string());
  return run_training(task, config, phase2, options);
}

}  // namespace hrlnav

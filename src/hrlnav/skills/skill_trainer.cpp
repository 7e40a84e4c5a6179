#include "hrlnav/skills/skill_trainer.hpp"

#include <optional>

#include <torch/torch.h>

#include "hrlnav/core/error.hpp"
#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/skill_agent.hpp"
#include "hrlnav/skills/skill_relabelling.hpp"
#include "hrlnav/skills/training_loop.hpp"

namespace hrlnav {

namespace {

/// Phase 1: the skill vector is drawn per episode and is part of the input; the
/// reward is the skill-weighted sum of the environment's terms.
class SkillTask : public TrainingTask {
 public:
  SkillTask(const TrainingConfig& config, const NavEnvConfig& env)
      : config_(config),
        skills_(static_cast<std::size_t>(config.envs)),
        penalty_rates_(static_cast<std::size_t>(config.envs), 0.0),
        eval_skill_(parse_skill(config.eval_skill)) {
    encoding_.robot = env.robot;
    rays_ = env.lidar.rays;
    arrival_credit_ = config.arrival_credit ? env.robot.v_max / (1.0 - config.sac.gamma) : 0.0;
    if (const double ratio = her_ratio_for(config, "low"); ratio > 0.0) {
      relabelling_ = skill_relabelling(ratio, encoding_, {config.reward_scale, arrival_credit_, env.goal_tolerance});
    }
  }

  std::string phase() const override { return "low"; }
  const ObservationEncoding& encoding() const override { return encoding_; }
  int feature_dim() const override { return ObservationEncoding::kBaseFeatures + 5; }
  int action_dim() const override { return 2; }
  int achieved_dim() const override { return relabelling_ ? kSkillAchievedDim : 0; }

  void begin_episode(int env, Rng& rng) override {
    skills_[static_cast<std::size_t>(env)] = random_skill(rng, config_.skill_low, config_.skill_high);
    penalty_rates_[static_cast<std::size_t>(env)] = 0.0;
  }

  // The skill vector alone (as before the crash price), or with the penalty rate.
  nlohmann::json episode_state(int env) const override {
    const auto i = static_cast<std::size_t>(env);
    if (!config_.crash_pays_penalties) return skills_[i];
    return {{"skill", skills_[i]}, {"penalty_rate", penalty_rates_[i]}};
  }
  void restore_episode_state(int env, const nlohmann::json& state, const std::string& source) override {
    const auto i = static_cast<std::size_t>(env);
    try {
      if (state.is_object()) {
        skills_[i] = state.at("skill").get<SkillVector>();
        penalty_rates_[i] = state.at("penalty_rate").get<double>();
      } else {
        skills_[i] = state.get<SkillVector>();
        penalty_rates_[i] = 0.0;
      }
    } catch (const nlohmann::json::exception&) {
      throw InputError(source, "state.envs.task", "expected the episode's skill vector (5 numbers)");
    }
  }

  void encode(int env, const Observation& obs, const Pose2& pose, std::span<float> features,
              std::span<float> achieved) override {
    encoding_.encode_features(obs, skills_[static_cast<std::size_t>(env)], features);
    if (!achieved.empty()) encode_achieved_pose_and_goal_distance(pose, obs.goal_distance, achieved);
  }

  std::vector<Twist> commands(const torch::Tensor& actions, const torch::Tensor&, const torch::Tensor&) override {
    return twists_from_actions(encoding_, actions);
  }

  double reward(int env, const StepResult& step) override {
    const auto i = static_cast<std::size_t>(env);
    double r = skill_reward(step.terms, skills_[i], config_.reward_scale, arrival_credit_);
    if (!config_.crash_pays_penalties) return r;
    // A crash step's own discomfort reads 0 (the scan is inside the footprint): the
    // rate it escapes is the one of the step before.
    if (step.terms.crash > 0.0 && step.terminated) {
      r -= config_.reward_scale * penalty_rates_[i] / (1.0 - config_.sac.gamma);
    } else {
      penalty_rates_[i] = skill_penalty_rate(step.terms, skills_[i]);
    }
    return r;
  }

  const learn::GoalRelabelling* relabelling() const override { return relabelling_ ? &*relabelling_ : nullptr; }

  nlohmann::json policy_info() const override { return skill_policy_info(encoding_); }

  std::unique_ptr<Agent> evaluation_agent(const std::filesystem::path& policy_file) const override {
    auto policy = std::make_shared<const learn::Policy>(learn::Policy::load(policy_file));
    return std::make_unique<SkillAgent>(policy, eval_skill_, "skill:" + policy_file.string() + ":" + config_.eval_skill,
                                        rays_);
  }

 private:
  const TrainingConfig& config_;
  ObservationEncoding encoding_;
  int rays_ = 0;
  double arrival_credit_ = 0.0;
  std::vector<SkillVector> skills_;
  /// Per environment, the penalty rate of its last step that was no crash.
  std::vector<double> penalty_rates_;
  SkillVector eval_skill_;
  std::optional<learn::GoalRelabelling> relabelling_;
};

}  // namespace

TrainSummary train_skills(const TrainingConfig& config, const Scenario& scenario, const TrainOptions& options) {
  if (!config.travel_memory.empty()) {
    throw InputError(config.source, "travel_memory", "is phase 2's (the high level's); a skill family has none");
  }
  Scenario phase1 = scenario;
  // The reference ends an episode at a crash; without, the robot is put back where it was.
  phase1.env.end_on_crash = crash_ends_episode_for(config, "low");
  phase1.env.restore_pose_on_crash = true;
  SkillTask task(config, phase1.env);
  return run_training(task, config, phase1, options);
}

}  // namespace hrlnav

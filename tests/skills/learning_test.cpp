// End-to-end learning check: if SAC, the replay buffer, the skill reward or the
// observation encoding is broken, the robot does not learn to reach a near goal.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "hrlnav/eval/evaluation.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/skill_agent.hpp"
#include "hrlnav/skills/skill_trainer.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav {
namespace {

/// The test room without obstacles, without scan noise, 20 s per episode.
Scenario near_goal_room() {
  Scenario s = testing::small_room();
  s.name = "near-goal room";
  s.source = "learning_test";
  s.env.outdoor.obstacles = 0;
  s.env.max_steps = 100;
  s.env.noise_std_max = 0.0;
  return s;
}

TrainingConfig fast_config() {
  TrainingConfig c;
  c.source = "learning_test";
  c.sac.network = {8, 64, 64};
  c.sac.batch_size = 64;
  c.sac.actor_lr = c.sac.critic_lr = c.sac.alpha_lr = 1e-3;
  c.sac.tau = 0.01;
  c.sac.initial_alpha = 0.1;
  c.epochs = 14;
  c.steps_per_epoch = 500;
  c.updates_per_epoch = 500;
  c.warmup_steps = 1000;
  c.replay_capacity = 100000;
  c.envs = 4;
  c.eval_every = 0;
  // One fixed skill without a forward-speed bonus, so that reaching the goal is
  // the optimal behaviour (a forward bonus can make circling pay more).
  c.skill_low = c.skill_high = {0.1, 0.2, 0.0, 0.0, 0.0};
  c.threads = 2;
  return c;
}

void expect_learning_to_reach_a_near_goal(learn::Precision precision) {
  const auto out = std::filesystem::temp_directory_path() / ("hrlnav_learning_test_" + learn::to_string(precision));
  std::filesystem::remove_all(out);
  const Scenario room = near_goal_room();
  TrainOptions options;
  options.out = out;
  options.seed = 3;
  options.progress = false;
  TrainingConfig config = fast_config();
  config.sac.encoder_precision = precision;
  const TrainSummary summary = train_skills(config, room, options);
  EXPECT_EQ(summary.epochs_done, 14);
  std::printf("trained in %.0f s: %.1f updates/s, %.0f env steps/s\n", summary.wall_time_s, summary.updates_per_s,
              summary.env_steps_per_s);

  auto policy = std::make_shared<const learn::Policy>(learn::Policy::load(out / "policy.pt"));
  const SkillAgent agent(policy, parse_skill("w=0.1,0.2,0,0,0"), "skill", room.env.lidar.rays);
  EvalOptions eo;
  eo.episodes = 50;
  eo.seed = 12345;  // episodes the training never saw
  eo.progress = false;
  eo.jobs = 2;
  const EvalSummary result = summarize(evaluate(room, agent, eo));
  EXPECT_GE(result.success.value, 0.9) << "collisions " << result.collision.value << ", timeouts "
                                       << result.timeout.value;
  std::printf("evaluation: success %.2f, collisions %.2f\n", result.success.value, result.collision.value);
  std::filesystem::remove_all(out);
}

TEST(Learning, SacLearnsToReachANearGoal) { expect_learning_to_reach_a_near_goal(learn::Precision::float32); }

// Trained with the bfloat16 encoder, evaluated in float32 as deployed.
TEST(Learning, SacLearnsToReachANearGoalWithABfloat16Encoder) {
  expect_learning_to_reach_a_near_goal(learn::Precision::bfloat16);
}

}  // namespace
}  // namespace hrlnav

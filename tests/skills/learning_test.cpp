// End-to-end learning check: if SAC, the replay buffer, the skill reward or the
// observation encoding is broken, the robot does not learn to reach a near goal.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "hrlnav/skills/skill_trainer.hpp"
#include "support/learning_task.hpp"

namespace hrlnav {
namespace {

void expect_learning_to_reach_a_near_goal(learn::Precision precision, bool shared_encoder = false,
                                          double min_success = 0.9) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("hrlnav_learning_test_" + learn::to_string(precision) + (shared_encoder ? "_shared" : ""));
  std::filesystem::remove_all(out);
  const Scenario room = testing::near_goal_room();
  TrainOptions options;
  options.out = out;
  options.seed = 3;
  options.progress = false;
  TrainingConfig config = testing::learning_task();
  config.sac.encoder_precision = precision;
  config.sac.shared_encoder = shared_encoder;
  const TrainSummary summary = train_skills(config, room, options);
  EXPECT_EQ(summary.epochs_done, 14);
  std::printf("trained in %.0f s: %.1f updates/s, %.0f env steps/s\n", summary.wall_time_s, summary.updates_per_s,
              summary.env_steps_per_s);

  const EvalSummary result = testing::evaluate_learning_task(out / "policy.pt");
  EXPECT_GE(result.success.value, min_success)
      << "collisions " << result.collision.value << ", timeouts " << result.timeout.value;
  std::printf("evaluation: success %.2f, collisions %.2f\n", result.success.value, result.collision.value);
  std::filesystem::remove_all(out);
}

TEST(Learning, SacLearnsToReachANearGoal) { expect_learning_to_reach_a_near_goal(learn::Precision::float32); }

// Trained with the bfloat16 encoder, evaluated in float32 as deployed.
// Where the CPU lacks it, LibTorch emulates bfloat16 at a tenth of the float32 rate and
// `auto` never chooses it, so there is no run of ours to be at parity with.
TEST(Learning, SacLearnsToReachANearGoalWithABfloat16Encoder) {
  if (learn::native_precision() != learn::Precision::bfloat16) GTEST_SKIP() << "this CPU has no native bfloat16";
  expect_learning_to_reach_a_near_goal(learn::Precision::bfloat16);
}

// One encoder for the critics, read detached by the actor (sac.shared_encoder), at the
// default precision. It learns this task a little worse than separate networks (success
// 0.84-1.0 over seeds 3-6 in bfloat16 and float32 on an AMX Xeon, 0.74-1.0 over seeds 3-5
// on an AVX2 EPYC, against 0.96-1.0 over seeds 4-6), so its floor is lower; a broken
// update stays far below either.
TEST(Learning, SacLearnsToReachANearGoalWithASharedEncoder) {
  expect_learning_to_reach_a_near_goal(learn::native_precision(), true, 0.7);
}

}  // namespace
}  // namespace hrlnav

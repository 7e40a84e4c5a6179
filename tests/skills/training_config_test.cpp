#include "hrlnav/skills/training_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/expect_input_error.hpp"

namespace hrlnav {
namespace {

TEST(TrainingConfig, DefaultsAreThePapersPhaseOne) {
  const TrainingConfig c = parse_training_config("{}", "empty.yaml");
  EXPECT_EQ(c.epochs, 121);
  EXPECT_EQ(c.steps_per_epoch, 5000);
  EXPECT_EQ(c.updates_per_epoch, 1000);
  EXPECT_EQ(c.warmup_steps, 5000);
  EXPECT_EQ(c.replay_capacity, 5'000'000);
  EXPECT_DOUBLE_EQ(c.sac.actor_lr, 1e-4);
  EXPECT_DOUBLE_EQ(c.sac.tau, 5e-4);
  EXPECT_DOUBLE_EQ(c.sac.gamma, 0.99);
  EXPECT_EQ(c.sac.batch_size, 256);
  EXPECT_DOUBLE_EQ(c.reward_scale, 15.0);
}

TEST(TrainingConfig, PresetsLoadAndThePaperPresetIsTheReference) {
  const TrainingConfig paper = load_training_config("low", "paper");
  const TrainingConfig defaults = parse_training_config("{}", "x");
  EXPECT_EQ(paper.epochs, defaults.epochs);
  EXPECT_FALSE(paper.arrival_credit);                                // the reference reward, unchanged
  EXPECT_EQ(load_training_config("high", "paper").crash_cost, 0.0);  // phase 2: the paper's reward
  EXPECT_EQ(paper.goal_curriculum.epochs, 0);                        // and its goal distances from the start
  EXPECT_EQ(her_ratio_for(paper, "low"), 0.0);                       // no low-level relabelling
  EXPECT_EQ(her_ratio_for(load_training_config("high", "paper"), "high"), 0.8);
  EXPECT_FALSE(parse_training_config("env: {crash_ends_episode: false}", "x").crash_ends_episode.value_or(true));
  EXPECT_TRUE(crash_ends_episode_for(paper, "low"));  // a crash ends phase 1's episodes
  EXPECT_FALSE(crash_ends_episode_for(load_training_config("high", "paper"), "high"));  // and puts phase 2's robot back
  EXPECT_EQ(paper.replay_capacity, defaults.replay_capacity);
  EXPECT_DOUBLE_EQ(paper.sac.critic_lr, defaults.sac.critic_lr);
  const TrainingConfig cpu = load_training_config("low", "cpu");
  // Less gradient work than the reference (updates x batch), tuned for a CPU.
  EXPECT_LT(cpu.epochs * cpu.updates_per_epoch * cpu.sac.batch_size,
            paper.epochs * paper.updates_per_epoch * paper.sac.batch_size);
  EXPECT_EQ(her_ratio_for(cpu, "low"), 0.5);
  testing::expect_input_error([] { (void)load_training_config("low", "turbo"); }, "turbo", "config", "turbo");
}

TEST(TrainingConfig, EveryDocumentedConfigLoads) {
  // The configs docs/TRAINING.md tells people to run must not drift from the parser.
  const std::filesystem::path root = std::filesystem::path(HRLNAV_TEST_DATA_DIR).parent_path().parent_path();
  const std::filesystem::path docs = root / "docs" / "training";
  int loaded = 0;
  for (const auto& dir : {docs, root / "configs"}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      const std::string stem = entry.path().stem().string();
      if (stem.starts_with("long_") || stem.starts_with("gring_")) continue;  // the baselines' (baselines_test)
      const std::string phase = entry.path().stem().string().starts_with("high") ? "high" : "low";
      EXPECT_NO_THROW((void)load_training_config(phase, entry.path().string())) << entry.path();
      ++loaded;
    }
  }
  EXPECT_GE(loaded, 13);
  const TrainingConfig slam = load_training_config("low", (root / "configs" / "low_slam.yaml").string());
  EXPECT_EQ(slam.scenario, "training-slam");
  EXPECT_EQ(static_cast<std::int64_t>(slam.epochs) * slam.updates_per_epoch * slam.sac.batch_size, 121LL * 1000 * 256)
      << "the reference's phase-1 budget";
  const TrainingConfig scratch = load_training_config("low", (docs / "low_cpu_narrow_scratch.yaml").string());
  EXPECT_TRUE(scratch.save_replay) << "a run meant to span sessions keeps its replay buffer";
}

TEST(TrainingConfig, RelabellingDefaultsDependOnThePhase) {
  const TrainingConfig unset = parse_training_config("{}", "x");
  EXPECT_EQ(her_ratio_for(unset, "low"), 0.0);
  EXPECT_EQ(her_ratio_for(unset, "high"), 0.8);
  const TrainingConfig set = parse_training_config("her_ratio: 0.5", "x");
  EXPECT_EQ(her_ratio_for(set, "low"), 0.5);
  EXPECT_EQ(her_ratio_for(set, "high"), 0.5);
  EXPECT_EQ(unset.her_from_epoch, 1) << "relabelling from the first epoch unless told otherwise";
  EXPECT_EQ(parse_training_config("{her_ratio: 0.5, her_from_epoch: 61}", "x").her_from_epoch, 61);
}

TEST(TrainingConfig, ReadsEverySection) {
  const TrainingConfig c = parse_training_config(R"(
sac: {actor_lr: 0.001, batch_size: 64, hidden: 32, auto_entropy: false, encoder_precision: bfloat16, anchor_weight: 2,
      anchor_decay_updates: 500, n_step: 5, shared_encoder: true}
schedule: {epochs: 3, steps_per_epoch: 100, updates_per_epoch: 0, warmup_steps: 0, critic_warmup_updates: 40}
replay: {capacity: 5000, save_with_checkpoint: true}
env: {envs: 2, scenario: mall, reward_scale: 10, arrival_credit: true, crash_cost: 5, crash_ends_episode: true,
      goal_curriculum: {epochs: 7, start: [1, 3]}}
skills: {low: [0.1, 0.2, 0, 0, 0], high: [0.1, 0.2, 0, 0, 0.2]}
eval: {every: 0, episodes: 3, skill: safe}
threads: 1
)",
                                                 "c.yaml");
  EXPECT_DOUBLE_EQ(c.sac.actor_lr, 0.001);
  EXPECT_EQ(c.sac.batch_size, 64);
  EXPECT_EQ(c.sac.network.hidden, 32);
  EXPECT_FALSE(c.sac.auto_entropy);
  EXPECT_EQ(c.sac.encoder_precision, learn::Precision::bfloat16);
  EXPECT_DOUBLE_EQ(c.sac.anchor_weight, 2.0);
  EXPECT_EQ(c.sac.anchor_decay_updates, 500);
  EXPECT_EQ(c.sac.n_step, 5);
  EXPECT_TRUE(c.sac.shared_encoder);
  EXPECT_EQ(c.updates_per_epoch, 0);
  EXPECT_EQ(c.critic_warmup_updates, 40);
  EXPECT_TRUE(c.save_replay);
  EXPECT_EQ(c.scenario, "mall");
  EXPECT_TRUE(c.arrival_credit);
  EXPECT_DOUBLE_EQ(c.crash_cost, 5.0);
  EXPECT_EQ(c.crash_ends_episode, std::optional<bool>(true));
  EXPECT_EQ(c.goal_curriculum.epochs, 7);
  EXPECT_DOUBLE_EQ(c.goal_curriculum.start_min, 1.0);
  EXPECT_DOUBLE_EQ(c.goal_curriculum.start_max, 3.0);
  EXPECT_DOUBLE_EQ(c.skill_high[4], 0.2);
  EXPECT_EQ(c.eval_skill, "safe");
  EXPECT_EQ(c.threads, 1);
}

TEST(GoalCurriculum, WidensLinearlyToTheScenariosRangeAndStaysThere) {
  const GoalCurriculum c{.epochs = 4, .start_min = 2.0, .start_max = 6.0};
  EXPECT_EQ(goal_distance_range(c, 10.0, 20.0, 0), std::pair(2.0, 6.0));
  EXPECT_EQ(goal_distance_range(c, 10.0, 20.0, 2), std::pair(6.0, 13.0));
  EXPECT_EQ(goal_distance_range(c, 10.0, 20.0, 4), std::pair(10.0, 20.0));
  EXPECT_EQ(goal_distance_range(c, 10.0, 20.0, 50), std::pair(10.0, 20.0));
  EXPECT_EQ(goal_distance_range(GoalCurriculum{}, 10.0, 20.0, 0), std::pair(10.0, 20.0));  // off
}

TEST(TrainingConfig, BadValuesNameTheFileAndKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sac: {learning_rate: 0.1}", "sac.learning_rate"},
      {"sac: {tau: 0}", "sac.tau"},
      {"sac: {gamma: 1.5}", "sac.gamma"},
      {"sac: {batch_size: 0}", "sac.batch_size"},
      {"sac: {encoder_precision: float16}", "sac.encoder_precision"},
      {"sac: {batch_size: 12.5}", "sac.batch_size"},
      {"sac: {anchor_weight: -1}", "sac.anchor_weight"},
      {"sac: {anchor_decay_updates: 0}", "sac.anchor_decay_updates"},
      {"sac: {n_step: 0}", "sac.n_step"},
      {"sac: {n_step: 5000}", "sac.n_step"},
      {"sac: {shared_encoder: sometimes}", "sac.shared_encoder"},
      {"schedule: {epochs: -1}", "schedule.epochs"},
      {"schedule: {warmup_steps: many}", "schedule.warmup_steps"},
      {"schedule: {critic_warmup_updates: -5}", "schedule.critic_warmup_updates"},
      {"replay: {capacity: 10}", "replay.capacity"},
      {"env: {envs: 0}", "env.envs"},
      {"env: {arrival_credit: maybe}", "env.arrival_credit"},
      {"env: {crash_cost: -1}", "env.crash_cost"},
      {"env: {crash_ends_episode: yes please}", "env.crash_ends_episode"},
      {"env: {goal_curriculum: {epochs: -2}}", "env.goal_curriculum.epochs"},
      {"env: {goal_curriculum: {start: [5, 2]}}", "env.goal_curriculum.start"},
      {"env: {goal_curriculum: {start: [-1, 2]}}", "env.goal_curriculum.start"},
      {"env: {goal_curriculum: {start: 3}}", "env.goal_curriculum.start"},
      {"env: {goal_curriculum: {speed: 3}}", "env.goal_curriculum.speed"},
      {"skills: {low: [0, 0, 0]}", "skills.low"},
      {"skills: {high: [0.5, 0, 0, 0, 0]}", "skills.high"},
      {"skills: {low: [0.2, 0, 0, 0, 0], high: [0.1, 0.2, 0.2, 0.2, 0.2]}", "skills"},
      {"her_ratio: 2", "her_ratio"},
      {"her_from_epoch: 0", "her_from_epoch"},
      {"epochs: 3", "epochs"},
      {"sac: [1, 2]", "sac"},
      {"[1, 2", "yaml"},
  };
  for (const auto& [text, field] : cases) {
    testing::expect_input_error([&] { (void)parse_training_config(text, "bad.yaml"); }, "bad.yaml", field, text);
  }
}

}  // namespace
}  // namespace hrlnav

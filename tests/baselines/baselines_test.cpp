// The PPO baselines: LONG's stacked-scan inputs and reward, GRING's inputs and reward,
// their configs, policy files and agents, and the trainer's outputs, stop and resume.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "hrlnav/baselines/baseline_agent.hpp"
#include "hrlnav/baselines/baseline_config.hpp"
#include "hrlnav/baselines/gring_baseline.hpp"
#include "hrlnav/baselines/learned_crowd.hpp"
#include "hrlnav/baselines/long_baseline.hpp"
#include "hrlnav/baselines/ppo_trainer.hpp"
#include "hrlnav/baselines/scan_history.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/hierarchy/hrl_agent.hpp"
#include "hrlnav/learn/ppo.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/skill_agent.hpp"
#include "hrlnav/skills/training_config.hpp"
#include "support/crowd_checks.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav {
namespace {

TEST(ScanHistory, HoldsTheLastScansOldestFirstAndTheFirstScanAtAnEpisodesStart) {
  ScanHistory history(3, 2);
  std::vector<float> out(6);
  history.reset(std::vector<float>{1, 2});
  history.write(out);
  EXPECT_EQ(out, (std::vector<float>{1, 2, 1, 2, 1, 2}));
  history.push(std::vector<float>{3, 4});
  history.push(std::vector<float>{5, 6});
  history.push(std::vector<float>{7, 8});
  history.write(out);
  EXPECT_EQ(out, (std::vector<float>{3, 4, 5, 6, 7, 8}));
  EXPECT_THROW(history.push(std::vector<float>{1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(ScanHistory(0, 2), std::invalid_argument);
}

StepResult step_with(double success, double crash, double progress, double w) {
  StepResult r;
  r.terms.success = success;
  r.terms.crash = crash;
  r.terms.progress = progress;
  r.terms.rotation = w * w;
  return r;
}

TEST(LongReward, AddsArrivalOrProgressCollisionAndFastTurning) {
  const LongReward reward;
  const double w_max = 1.0;  // Long et al.'s robots: the penalty starts at 0.7 rad/s
  EXPECT_DOUBLE_EQ(long_reward(reward, step_with(0, 0, 0.1, 0.5), w_max), 2.5 * 0.1);
  EXPECT_DOUBLE_EQ(long_reward(reward, step_with(0, 0, 0.1, -0.8), w_max), 2.5 * 0.1 - 0.1 * 0.8);
  EXPECT_DOUBLE_EQ(long_reward(reward, step_with(1, 0, 0.1, 0.0), w_max), 15.0);
  EXPECT_DOUBLE_EQ(long_reward(reward, step_with(0, 1, -0.05, 0.0), w_max), -15.0 - 2.5 * 0.05);
  // Our robot turns at most at 0.64 rad/s: the threshold scales with it.
  EXPECT_NEAR(long_reward(reward, step_with(0, 0, 0.0, 0.5), 0.64), -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(long_reward(reward, step_with(0, 0, 0.0, 0.4), 0.64), 0.0);
}

TEST(LongConfig, ThePresetHasLongEtAlsSettingsAndBadKeysAreNamed) {
  const BaselineTrainingConfig c = load_baseline_config("long", "paper");
  EXPECT_DOUBLE_EQ(c.ppo.gae_lambda, 0.95);
  EXPECT_DOUBLE_EQ(c.ppo.policy_lr, 5e-5);
  EXPECT_DOUBLE_EQ(c.ppo.value_lr, 1e-3);
  EXPECT_EQ(c.ppo.policy_epochs, 20);
  EXPECT_EQ(c.ppo.value_epochs, 10);
  EXPECT_EQ(c.steps_per_iteration, 8000);
  EXPECT_EQ(c.long_settings.frames, 3);
  EXPECT_EQ(c.goal_curriculum.epochs, 20);
  const auto error_of = [](const std::string& yaml) {
    try {
      (void)parse_baseline_config("long", yaml, "cfg.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("ppo: {clip: 2}").find("ppo.clip"), std::string::npos);
  EXPECT_NE(error_of("ppo: {learning_rate: 1}").find("ppo.learning_rate: unknown key"), std::string::npos);
  EXPECT_NE(error_of("inputs: {frames: 0}").find("inputs.frames"), std::string::npos);
  EXPECT_NE(error_of("env: {goal_curriculum: {epochs: 3}}").find("env.goal_curriculum.epochs"), std::string::npos);
  EXPECT_NE(error_of("schedule: {steps_per_iteration: 4}\nenv: {envs: 8}").find("schedule.steps_per_iteration"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("cfg.yaml"), std::string::npos);
  EXPECT_NE(error_of("reward: {goal: 10}").find("reward.goal: unknown key"), std::string::npos);  // GRING's
  EXPECT_THROW((void)load_baseline_config("long", "no_such_preset"), InputError);
}

class LongFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hrlnav_long_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static learn::PpoConfig small_ppo() {
    learn::PpoConfig c;
    c.network = {4, 16, 16};
    c.encoder_precision = learn::Precision::float32;
    return c;
  }
  std::filesystem::path dir_;
};

TEST_F(LongFiles, ALongPolicyDrivesAndOtherPoliciesAreRefusedByName) {
  const int rays = LidarConfig{}.rays;
  const LongMethod method{LongSettings{}};
  const learn::Ppo ppo(method.shape(rays), 2, small_ppo(), 1);
  ppo.save_policy(dir_ / "long.pt", method.policy_info());
  const std::unique_ptr<Agent> agent = make_navigation_agent("long:" + (dir_ / "long.pt").string());
  agent->reset(1);
  Observation obs;
  obs.scan.assign(static_cast<std::size_t>(rays), 3.0F);
  obs.goal_distance = 5.0;
  const Twist first = agent->act(obs);
  EXPECT_TRUE(std::isfinite(first.v) && std::isfinite(first.w));
  EXPECT_EQ(agent->clone()->act(obs).v, agent->clone()->act(obs).v);

  // A skill family's file (one scan, 9 features) is not a LONG policy.
  const learn::Ppo skills({rays, ObservationEncoding::kBaseFeatures + 5, 1}, 2, small_ppo(), 2);
  skills.save_policy(dir_ / "skills.pt", skill_policy_info(ObservationEncoding{}));
  try {
    (void)make_navigation_agent("long:" + (dir_ / "skills.pt").string());
    FAIL() << "a skill family was accepted as LONG";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "info.kind");
    EXPECT_NE(std::string(e.what()).find("skills.pt"), std::string::npos);
  }
  // Nor is a LONG file whose info disagrees with its network.
  LongSettings two;
  two.frames = 2;
  ppo.save_policy(dir_ / "mismatch.pt", LongMethod(two).policy_info());
  try {
    (void)make_navigation_agent("long:" + (dir_ / "mismatch.pt").string());
    FAIL() << "frames and network disagree";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "signal_channels");
  }
  // And a LONG file is not a skill family.
  EXPECT_THROW((void)make_navigation_agent("skill:" + (dir_ / "long.pt").string() + ":safe"), InputError);
  EXPECT_THROW((void)make_navigation_agent("long:"), std::invalid_argument);
}

TEST(GringReward, PaysApproachGoalAndCollisionsAsTheReferenceDoes) {
  const GringReward weights;
  GringRewardState reward(weights, 0.2);
  const auto step = [](double progress, double v, double w) {
    StepResult r;
    r.terms.progress = progress;
    r.observation.velocity = {v, w};
    return r;
  };
  EXPECT_DOUBLE_EQ(reward.reward(step(0.1, 0.5, 0.0), nullptr), 4.5 * 0.1);
  EXPECT_DOUBLE_EQ(reward.reward(step(-0.1, 0.5, 0.0), nullptr), -5.5 * 0.1);
  EXPECT_DOUBLE_EQ(reward.reward(step(0.0, 0.0, 0.3), nullptr), -0.01);   // turning on the spot
  EXPECT_DOUBLE_EQ(reward.reward(step(0.0, 0.0, 0.0), nullptr), -0.001);  // standing still
  StepResult crash = step(0.0, 0.3, 0.0);
  crash.info.crash = true;
  EXPECT_DOUBLE_EQ(reward.reward(crash, nullptr), -15.0);
  crash.info.crash_with_pedestrian = true;
  EXPECT_DOUBLE_EQ(reward.reward(crash, nullptr), -7.0);
  StepResult goal = step(0.05, 0.3, 0.0);
  goal.info.success = true;
  EXPECT_DOUBLE_EQ(reward.reward(goal, nullptr), 10.0 + 4.5 * 0.05);
}

TEST(GringInputs, TheScanInMetresAndTheGoalAsTheWaypointRoundedTo5cm) {
  GringSettings settings;
  GringInputs inputs(settings);
  Observation obs;
  obs.scan = {0.123F, 7.9F, 2.0F};
  obs.goal_distance = 2.0;
  obs.goal_angle = M_PI / 2;
  inputs.begin(obs);
  std::vector<float> signal(3), features(2);
  inputs.write(signal, features);
  EXPECT_FLOAT_EQ(signal[0], 0.10F);
  EXPECT_FLOAT_EQ(signal[1], 6.0F);  // clipped to the scan range the network was built for
  EXPECT_FLOAT_EQ(signal[2], 2.0F);
  EXPECT_NEAR(features[0], 0.0, 1e-6);
  EXPECT_NEAR(features[1], 2.0, 1e-6);
}

TEST(GringInputs, AGoalBeyondTheClipReadsAsAWaypointAtTheClipInItsDirection) {
  GringSettings settings;
  settings.encoding.goal_distance_clip = 20.0;
  GringInputs inputs(settings);
  Observation obs;
  obs.scan = {1.0F};
  obs.goal_distance = 57.0;
  obs.goal_angle = std::atan2(3.0, 4.0);
  inputs.begin(obs);
  std::vector<float> signal(1), features(2);
  inputs.write(signal, features);
  EXPECT_NEAR(features[0], 16.0, 1e-5);
  EXPECT_NEAR(features[1], 12.0, 1e-5);
  settings.encoding.goal_distance_clip = 0.0;  // files without a clip read the goal as it is
  GringInputs unclipped(settings);
  unclipped.begin(obs);
  unclipped.write(signal, features);
  EXPECT_NEAR(features[0], 45.6, 1e-4);
}

TEST_F(LongFiles, AGringPolicyDrivesAndIsNotTakenForLong) {
  const int rays = LidarConfig{}.rays;
  const GringMethod method{GringSettings{}};
  const learn::Ppo ppo(method.shape(rays), 2, small_ppo(), 3);
  ppo.save_policy(dir_ / "gring.pt", method.policy_info());
  const std::unique_ptr<Agent> agent = make_navigation_agent("gring:" + (dir_ / "gring.pt").string());
  Observation obs;
  obs.scan.assign(static_cast<std::size_t>(rays), 3.0F);
  obs.goal_distance = 5.0;
  const Twist t = agent->act(obs);
  EXPECT_TRUE(std::isfinite(t.v) && std::isfinite(t.w));
  try {
    (void)make_navigation_agent("long:" + (dir_ / "gring.pt").string());
    FAIL() << "a GRING policy was accepted as LONG";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "info.kind");
  }
}

TEST(BaselineConfig, EveryShippedBaselineConfigLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(configs_dir())) {
    const std::string stem = entry.path().stem().string();
    for (const std::string method : {"long", "gring"}) {
      if (!stem.starts_with(method + "_")) continue;
      EXPECT_NO_THROW((void)load_baseline_config(method, entry.path().string())) << entry.path();
      ++loaded;
    }
  }
  EXPECT_GE(loaded, 2);
}

TEST(BaselineConfig, GringsPresetHasItsReferenceSettings) {
  const BaselineTrainingConfig c = load_baseline_config("gring", "paper");
  EXPECT_EQ(c.method, "gring");
  EXPECT_DOUBLE_EQ(c.ppo.entropy_coef, 0.003);
  EXPECT_EQ(c.ppo.policy_epochs, 4);
  EXPECT_EQ(c.steps_per_iteration, 16 * 700);
  EXPECT_DOUBLE_EQ(c.gring_settings.reward.pedestrian_radius, 0.85);
  EXPECT_THROW((void)parse_baseline_config("gring", "inputs: {frames: 3}", "g.yaml"), InputError);
}

TEST_F(LongFiles, TheLearnedCrowdIsARegisteredCrowdModelThatRefusesOtherPolicies) {
  register_learned_crowd();
  const int rays = LidarConfig{}.rays;
  const LongMethod method{LongSettings{}};
  learn::Ppo(method.shape(rays), 2, small_ppo(), 1).save_policy(dir_ / "long.pt", method.policy_info());
  const std::string name = "learned:" + (dir_ / "long.pt").string();
  EXPECT_TRUE(is_crowd_model(name));
  EXPECT_NE(crowd_model_choices().find("learned:"), std::string::npos);
  // An untrained policy steers: the hard rules keep everyone out of walls and each other.
  Scenario mall = resolve_scenario("mall");
  mall.crowd_model = name;
  NavEnv env = mall.make_env();
  env.reset(3);
  for (int s = 0; s < 50 && !env.episode_over(); ++s) (void)env.step({0.0, 0.0});
  ASSERT_NE(env.population(), nullptr);
  for (const Circle& body : env.population()->bodies()) EXPECT_TRUE(std::isfinite(body.center.x));

  const GringMethod gring{GringSettings{}};
  learn::Ppo(gring.shape(rays), 2, small_ppo(), 2).save_policy(dir_ / "gring.pt", gring.policy_info());
  try {
    (void)make_crowd_model("learned:" + (dir_ / "gring.pt").string());
    FAIL() << "a GRING policy steered a crowd";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "info.kind");
  }
}

TEST(LearnedCrowd, ADenseCrowdOnTheShippedLongPolicyKeepsClearOfWallsAndEachOther) {
  const std::filesystem::path file =
      std::filesystem::path(HRLNAV_TEST_DATA_DIR).parent_path().parent_path() / "models" / "long.pt";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not shipped in this checkout";
  // The hard rules hold; how far people get is not asserted here: on the shipped policy,
  // trained for the robot's 1 m body, they cover 29 % of what their speed allows on average
  // (ORCA's 98 %, the social force's 92 %; docs/CROWD.md, "The learned crowd").
  testing::expect_dense_crowd_keeps_clear_and_walks(
      std::make_unique<LearnedCrowd>(std::make_shared<const learn::Policy>(learn::Policy::load(file))), 0.0);
}

BaselineTrainingConfig tiny_long(int iterations) {
  BaselineTrainingConfig c;
  c.source = "tiny";
  c.ppo.network = {4, 16, 16};
  c.ppo.policy_epochs = 2;
  c.ppo.value_epochs = 2;
  c.ppo.minibatch_size = 32;
  c.iterations = iterations;
  c.steps_per_iteration = 64;
  c.envs = 2;
  c.eval_every = 2;
  c.eval_episodes = 2;
  c.threads = 1;
  return c;
}

TEST_F(LongFiles, TrainingWritesItsOutputsAndAResumedRunCarriesOnFromTheLastIteration) {
  const Scenario room = testing::small_room();
  TrainOptions options;
  options.out = dir_;
  options.seed = 5;
  options.progress = false;
  const TrainSummary first = train_baseline(tiny_long(2), room, options);
  EXPECT_EQ(first.epochs_done, 2);
  EXPECT_EQ(first.env_steps, 128);
  EXPECT_EQ(first.updates, 2);
  EXPECT_EQ(first.best_eval_epoch, 2);
  for (const char* f : {"policy.pt", "policy_best.pt", "metrics.csv", "learning_curve.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / f)) << f;
  const learn::Policy policy = learn::Policy::load(dir_ / "policy.pt");
  EXPECT_EQ(policy.observation().signal_channels, 3);
  EXPECT_EQ(policy.info().at("kind"), "long");

  options.resume = true;
  const TrainSummary resumed = train_baseline(tiny_long(3), room, options);
  EXPECT_EQ(resumed.epochs_done, 3);
  EXPECT_EQ(resumed.env_steps, 192);
  EXPECT_EQ(resumed.updates, 3);
  std::ifstream csv(dir_ / "metrics.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 4);  // the header and a row per iteration, the first run's kept

  // A stop drops the iteration being collected: nothing moves on.
  std::atomic<bool> stop{true};
  options.stop = &stop;
  const TrainSummary stopped = train_baseline(tiny_long(5), room, options);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.epochs_done, 3);

  // A checkpoint of another network is refused by name.
  BaselineTrainingConfig other = tiny_long(5);
  other.long_settings.frames = 2;
  options.stop = nullptr;
  EXPECT_THROW((void)train_baseline(other, room, options), InputError);
}

}  // namespace
}  // namespace hrlnav

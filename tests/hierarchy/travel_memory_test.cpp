#include "hrlnav/hierarchy/travel_memory.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <numbers>
#include <thread>

#include "hrlnav/hierarchy/hierarchy_trainer.hpp"
#include "hrlnav/hierarchy/hrl_agent.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/skill_trainer.hpp"
#include "support/expect_input_error.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav {
namespace {

TravelMemoryConfig lags(std::vector<int> l) {
  TravelMemoryConfig c;
  c.lags = std::move(l);
  return c;
}

Observation moving(double v, double w) {
  Observation o;
  o.velocity = {v, w};
  return o;
}

/// Feeds `steps` observations at (v, w) after the episode's first and returns the last features.
std::vector<float> drive(TravelMemory& m, int steps, double v, double w) {
  std::vector<float> out(static_cast<std::size_t>(m.config().features()));
  m.observe(moving(0, 0), out);
  for (int i = 0; i < steps; ++i) m.observe(moving(v, w), out);
  return out;
}

TEST(TravelMemory, SeesWhereTheRobotWasBehindItOnAStraightRun) {
  TravelMemory m(lags({5, 20}));
  const double v = m.config().robot.v_max;
  const std::vector<float> f = drive(m, 10, v, 0.0);
  // 5 steps ago: the farthest it could have come, straight behind.
  EXPECT_NEAR(f[0], -0.5, 1e-6);
  EXPECT_NEAR(f[1], 0.0, 1e-6);
  // 20 steps ago is before the episode: its start, 10 of 20 steps' reach behind.
  EXPECT_NEAR(f[2], -0.25, 1e-6);
  EXPECT_NEAR(f[3], 0.0, 1e-6);
}

TEST(TravelMemory, ALoopBringsThePastBackToWhereTheRobotIs) {
  const int period = 40;
  TravelMemory m(lags({period / 2, period}));
  const double w = 2.0 * std::numbers::pi / (period * m.config().robot.dt);
  const std::vector<float> f = drive(m, 3 * period, 0.3, w);
  EXPECT_NEAR(f[2], 0.0, 1e-4) << "a full turn ago it was here";
  EXPECT_NEAR(f[3], 0.0, 1e-4);
  // Half a turn ago it was across the circle, to the robot's side (it turns left).
  EXPECT_GT(f[1], 0.1);
}

TEST(TravelMemory, TheFirstObservationOfAnEpisodeStartsAgain) {
  TravelMemory m(lags({3}));
  (void)drive(m, 10, 0.5, 0.0);
  m.reset();
  std::vector<float> out(2);
  m.observe(moving(0.5, 0.0), out);  // its velocity is the last episode's
  EXPECT_EQ(out, (std::vector<float>{0.0F, 0.0F}));
}

TEST(TravelMemory, ARestoredMemoryObservingTheSameStepGoesOnAsTheOriginal) {
  TravelMemory original(lags({2, 7}));
  std::vector<float> a(4), b(4);
  (void)drive(original, 9, 0.4, 0.2);
  const Observation last = moving(0.1, -0.3);
  original.observe(last, a);
  TravelMemory restored(lags({2, 7}));
  restored.restore(original.to_json(), "run/state.json");
  restored.observe(last, b);
  EXPECT_EQ(a, b);
  for (int i = 0; i < 12; ++i) {
    original.observe(moving(0.3, 0.05 * i), a);
    restored.observe(moving(0.3, 0.05 * i), b);
    EXPECT_EQ(a, b) << "step " << i;
  }
  // An episode saved after its first observation resumes as its first.
  TravelMemory fresh(lags({2}));
  std::vector<float> c(2);
  fresh.observe(moving(0, 0), c);
  TravelMemory again(lags({2}));
  again.restore(fresh.to_json(), "run/state.json");
  again.observe(moving(0.5, 0), c);
  EXPECT_EQ(c, (std::vector<float>{0.0F, 0.0F}));
}

TEST(TravelMemory, BadLagsStatesAndInfosAreRefusedByName) {
  EXPECT_THROW(TravelMemory(lags({0})), std::invalid_argument);
  EXPECT_THROW(TravelMemory(lags({20, 5})), std::invalid_argument);
  EXPECT_THROW(TravelMemory(lags({TravelMemoryConfig::kMaxLag + 1})), std::invalid_argument);
  TravelMemory m(lags({3}));
  testing::expect_input_error([&] { m.restore(nlohmann::json::parse(R"({"poses": [[0, 1]]})"), "s.json"); }, "s.json",
                              "state.travel_memory", "a pose of two numbers");
  const nlohmann::json five = {{"first", {0, 0, 0}}, {"poses", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}}};
  testing::expect_input_error([&] { m.restore(five, "s.json"); }, "s.json", "state.travel_memory",
                              "more poses than the lags keep");
  nlohmann::json info = to_json(lags({5, 50}));
  EXPECT_EQ(travel_memory_from_json(info, "high.pt").lags, (std::vector<int>{5, 50}));
  info["lags"] = {50, 5};
  testing::expect_input_error([&] { (void)travel_memory_from_json(info, "high.pt"); }, "high.pt", "info.travel_memory",
                              "descending lags");
  info.erase("dt");
  testing::expect_input_error([&] { (void)travel_memory_from_json(info, "high.pt"); }, "high.pt", "info.travel_memory",
                              "no dt");
}

TEST(TravelMemory, AConfigNamesItsLagsAndPhaseOneRefusesThem) {
  EXPECT_EQ(parse_training_config("travel_memory: [25, 100]\n", "high.yaml").travel_memory,
            (std::vector<int>{25, 100}));
  testing::expect_input_error([] { (void)parse_training_config("travel_memory: [2.5]\n", "high.yaml"); }, "high.yaml",
                              "travel_memory", "a fractional lag");
  TrainingConfig c = testing::tiny_training(1);
  c.source = "low.yaml";
  c.travel_memory = {10};
  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / "hrlnav_travel_memory_low";
  o.progress = false;
  testing::expect_input_error([&] { (void)train_skills(c, testing::small_room(), o); }, "low.yaml", "travel_memory",
                              "phase 1");
}

std::filesystem::path tiny_low_level() {
  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / "hrlnav_travel_memory_low_level";
  std::filesystem::remove_all(o.out);
  o.progress = false;
  (void)train_skills(testing::tiny_training(1), testing::small_room(), o);
  return o.out / "policy.pt";
}

TEST(TravelMemory, AHighLevelTrainedWithItDeploysWithItAndResumesMidEpisodeAsIfNeverStopped) {
  const std::filesystem::path low = tiny_low_level();
  TrainingConfig c = testing::tiny_training(3);
  c.source = "high.yaml";
  c.travel_memory = {4, 16};
  c.steps_per_epoch = 300;  // episodes of up to 40 steps run across the stops
  c.updates_per_epoch = 20;
  TrainOptions whole;
  whole.out = std::filesystem::temp_directory_path() / "hrlnav_travel_memory_whole";
  std::filesystem::remove_all(whole.out);
  whole.progress = false;
  (void)train_hierarchy(c, testing::small_room(), low, whole);
  const learn::Policy high = learn::Policy::load(whole.out / "policy.pt");
  EXPECT_EQ(high.observation().feature_dim, 4 + 4);
  EXPECT_EQ(high.info().at("travel_memory").at("lags"), nlohmann::json({4, 16}));

  const auto agent = make_navigation_agent("hrl:" + (whole.out / "policy.pt").string());
  NavEnv env(testing::small_room().env);
  Observation obs = env.reset(3);
  agent->reset(3);
  for (int i = 0; i < 20; ++i) {
    const Twist cmd = agent->act(obs);
    ASSERT_TRUE(std::isfinite(cmd.v) && std::isfinite(cmd.w));
    const StepResult r = env.step(cmd);
    if (r.terminated || r.truncated) break;
    obs = r.observation;
  }

  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / "hrlnav_travel_memory_stopped";
  std::filesystem::remove_all(o.out);
  o.progress = false;
  int stops = 0;
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::atomic<bool> stop{false};
    o.stop = &stop;
    std::thread watcher([&, attempt] {
      std::this_thread::sleep_for(std::chrono::milliseconds(30 + 41 * (attempt % 4) + 10 * attempt));
      stop = true;
    });
    const TrainSummary s = train_hierarchy(c, testing::small_room(), low, o);
    watcher.join();
    o.resume = true;
    if (!s.interrupted) break;
    ++stops;
  }
  EXPECT_GE(stops, 1);
  EXPECT_EQ(learn::Policy::load(o.out / "policy.pt").fingerprint(), high.fingerprint());

  // Resuming it with other lags is refused, as many as before or not.
  for (const std::vector<int>& other : {std::vector<int>{4, 32}, std::vector<int>{}}) {
    c.travel_memory = other;
    testing::expect_input_error([&] { (void)train_hierarchy(c, testing::small_room(), low, o); },
                                (o.out / "policy.pt").string(), "info.travel_memory", "other lags");
  }
  std::filesystem::remove_all(o.out);
  std::filesystem::remove_all(whole.out);
}

}  // namespace
}  // namespace hrlnav

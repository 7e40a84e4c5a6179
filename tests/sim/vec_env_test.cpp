#include "hrlnav/sim/vec_env.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hrlnav {
namespace {

Twist action_for(int env, int step) { return {0.5, 0.64 * std::sin(0.05 * step + env)}; }

struct Trace {
  std::vector<double> values;
  int episode_ends = 0;
};

Trace run(int threads, int steps) {
  NavEnvConfig config;
  config.max_steps = 60;  // many episode ends, so auto-reset is exercised
  const NavEnv prototype(config);
  VecEnv vec(prototype, 5, {.threads = threads});
  Trace trace;
  std::vector<Observation> obs = vec.reset(123);
  for (const auto& o : obs) trace.values.push_back(o.goal_distance);
  std::vector<Twist> actions(5);
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < 5; ++i) actions[static_cast<std::size_t>(i)] = action_for(i, s);
    const auto results = vec.step(actions);
    for (const StepResult& r : results) {
      trace.values.push_back(r.observation.goal_distance);
      trace.values.push_back(r.observation.scan[100]);
      trace.values.push_back(r.terms.progress);
      trace.episode_ends += (r.terminated || r.truncated) ? 1 : 0;
    }
  }
  return trace;
}

TEST(VecEnv, BitIdenticalForAnyThreadCount) {
  const Trace one = run(1, 150);
  const Trace two = run(2, 150);
  const Trace three = run(3, 150);
  EXPECT_GT(one.episode_ends, 5);
  EXPECT_EQ(one.values, two.values);
  EXPECT_EQ(one.values, three.values);
}

TEST(VecEnv, SlotsMatchASingleEnvWithDerivedSeeds) {
  NavEnvConfig config;
  config.max_steps = 10;
  const NavEnv prototype(config);
  VecEnv vec(prototype, 2, {.threads = 2});
  vec.reset(99);
  NavEnv solo(config);
  solo.reset(derive_seed(99, 1, 0));
  EXPECT_EQ(vec.env(1).goal(), solo.goal());
  std::vector<Twist> actions(2, Twist{0.0, 0.3});
  std::vector<StepResult> r;
  for (int i = 0; i < 10; ++i) {
    r = vec.step(actions);
    solo.step(actions[1]);
  }
  EXPECT_EQ(vec.final_poses()[1].x, solo.pose().x) << "the pose where the episode ended, not the new start";
  EXPECT_EQ(vec.final_poses()[1].theta, solo.pose().theta);
  EXPECT_TRUE(r[1].truncated);
  EXPECT_EQ(vec.episodes_started(1), 2U);
  // The new episode of slot 1 is episode 1 of its seed stream.
  solo.reset(derive_seed(99, 1, 1));
  EXPECT_EQ(vec.env(1).goal(), solo.goal());
  EXPECT_EQ(r[1].observation.goal_distance, solo.observation().goal_distance);
  EXPECT_EQ(vec.final_observations()[1].scan.size(), 512U);
}

TEST(VecEnv, GoalDistanceRangeAppliesToTheEpisodesSampledAfterIt) {
  NavEnvConfig config;
  config.max_steps = 5;  // an episode ends every 5 steps
  const NavEnv prototype(config);
  VecEnv vec(prototype, 3, {.threads = 2});
  vec.set_goal_distance_range(2.0, 4.0);
  const auto in_range = [](double d, double lo, double hi) { return d > lo && d < hi; };
  for (const Observation& o : vec.reset(7)) EXPECT_PRED3(in_range, o.goal_distance, 2.0, 4.0);
  vec.set_goal_distance_range(12.0, 14.0);
  std::vector<Twist> stop(3);
  int checked = 0;
  for (int s = 0; s < 30; ++s) {
    const auto results = vec.step(stop);
    // The first episode after the change was prepared before it; from the next on, the new range.
    if ((s + 1) % 5 == 0 && s >= 9) {
      for (const StepResult& r : results) EXPECT_PRED3(in_range, r.observation.goal_distance, 12.0, 14.0);
      checked += 3;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_THROW(vec.set_goal_distance_range(5.0, 5.0), std::invalid_argument);
  EXPECT_THROW(vec.set_goal_distance_range(-1.0, 5.0), std::invalid_argument);
}

TEST(VecEnv, BadArgumentsAreRejected) {
  const NavEnv prototype(NavEnvConfig{});
  EXPECT_THROW(VecEnv(prototype, 0), std::invalid_argument);
  EXPECT_THROW(VecEnv(prototype, 2, {.threads = 0}), std::invalid_argument);
  VecEnv vec(prototype, 2);
  vec.reset(1);
  std::vector<Twist> one(1);
  EXPECT_THROW(vec.step(one), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

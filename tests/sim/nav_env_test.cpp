#include "hrlnav/sim/nav_env.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "hrlnav/map/grid_planner.hpp"
#include "support/test_worlds.hpp"

namespace hrlnav {
namespace {

/// FNV-1a over the bytes of trivially copyable values.
struct Hasher {
  std::uint64_t h = 1469598103934665603ULL;
  template <typename T>
  void add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (const unsigned char b : bytes) h = (h ^ b) * 1099511628211ULL;
  }
};

/// A fixed, seed-independent action sequence.
Twist scripted_action(int step) { return {0.25 + 0.25 * std::sin(step * 0.1), 0.6 * std::sin(step * 0.037)}; }

std::uint64_t episode_hash(NavEnv& env, std::uint64_t seed, int steps) {
  Hasher h;
  Observation obs = env.reset(seed);
  for (const float r : obs.scan) h.add(r);
  for (int i = 0; i < steps && !env.episode_over(); ++i) {
    const StepResult r = env.step(scripted_action(i));
    h.add(env.pose().x);
    h.add(env.pose().y);
    h.add(env.pose().theta);
    for (const float s : r.observation.scan) h.add(s);
    h.add(r.terms.progress);
    h.add(r.terms.discomfort);
  }
  return h.h;
}

std::uint64_t episode_hash(NavEnvConfig config, std::uint64_t seed, int steps) {
  NavEnv env(std::move(config));
  return episode_hash(env, seed, steps);
}

TEST(NavEnv, ResetSamplesValidStartAndGoal) {
  for (const WorldKind kind : {WorldKind::kIndoor, WorldKind::kOutdoor}) {
    NavEnvConfig config;
    config.world = kind;
    NavEnv env(config);
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const Observation obs = env.reset(seed);
      const double d = distance(env.goal(), env.pose().position());
      EXPECT_GT(d, config.min_goal_distance);
      EXPECT_LT(d, config.max_goal_distance);
      EXPECT_NEAR(obs.goal_distance, d, 1e-12);
      EXPECT_TRUE(env.world().cost_map.is_free(env.pose().position()));
      EXPECT_TRUE(env.world().cost_map.is_free(env.goal()));
      ASSERT_GE(env.reference_path().size(), 2U);
      EXPECT_LE(polyline_length(env.reference_path()), config.max_path_ratio * d + 1.0);
      // Not starting in the discomfort zone.
      for (std::size_t i = 0; i < obs.scan.size(); ++i) {
        EXPECT_GE(obs.scan[i], env.discomfort_thresholds()[i] - 0.25);
      }
      EXPECT_LE(env.noise_std(), config.noise_std_max);
      EXPECT_EQ(obs.scan.size(), 512U);
    }
  }
}

TEST(NavEnv, GoalAngleIsInTheRobotFrame) {
  NavEnvConfig config;
  config.world = WorldKind::kOutdoor;
  NavEnv env(config);
  const Observation obs = env.reset(3);
  const Vec2 local = env.pose().inverse_transform(env.goal());
  EXPECT_NEAR(obs.goal_angle, std::atan2(local.y, local.x), 1e-12);
}

/// An empty 20 m room with a wall 2 m ahead of a fixed start.
NavEnvConfig wall_ahead(bool end_on_crash) {
  OccupancyGrid g = testing::walled_room(400, 400, 5);
  g.fill_rect({200, 100}, {205, 300}, OccupancyGrid::kOccupied);  // wall at x = 10 m
  NavEnvConfig c = testing::fixed_episode(std::move(g), {8.0, 10.0, 0.0}, {16.0, 10.0}, 1000);
  c.noise_std_max = 0.0;
  c.end_on_crash = end_on_crash;
  return c;
}

TEST(NavEnv, RewardTermsOfADriveIntoAWall) {
  NavEnv env(wall_ahead(true));
  Observation obs = env.reset(1);
  double distance_before = obs.goal_distance;
  bool discomfort_seen = false;
  StepResult r;
  for (int i = 0; i < 100; ++i) {
    r = env.step({0.5, 0.0});
    EXPECT_DOUBLE_EQ(r.terms.forward, 0.5);
    EXPECT_DOUBLE_EQ(r.terms.rotation, 0.0);
    EXPECT_EQ(r.terms.success, 0.0);
    if (r.info.crash) break;
    EXPECT_NEAR(r.terms.progress, distance_before - r.info.distance_to_goal, 1e-12);
    EXPECT_NEAR(r.terms.progress, 0.1, 1e-9);  // straight at the goal, 0.5 m/s * 0.2 s
    distance_before = r.info.distance_to_goal;
    if (r.info.discomfort) {
      discomfort_seen = true;
      EXPECT_GT(r.terms.discomfort, 0.0);
      EXPECT_LE(r.terms.discomfort, 1.0);
    } else {
      EXPECT_EQ(r.terms.discomfort, 0.0);
    }
  }
  EXPECT_TRUE(discomfort_seen);
  ASSERT_TRUE(r.info.crash);
  EXPECT_EQ(r.terms.crash, 1.0);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.terms.discomfort, 0.0);  // a crash is not also discomfort
  // Crash restores the previous pose: front of the collision box (0.6 m) short of the wall.
  EXPECT_LT(env.pose().x + 0.6, 10.0);
  EXPECT_THROW(env.step({0.1, 0.0}), std::logic_error);
}

TEST(NavEnv, CrashWithoutEndingKeepsTheRobotOut) {
  NavEnv env(wall_ahead(false));
  env.reset(1);
  int crashes = 0;
  for (int i = 0; i < 60; ++i) {
    const StepResult r = env.step({0.5, 0.0});
    crashes += r.info.crash ? 1 : 0;
    ASSERT_FALSE(r.terminated);
    // Put back, it did not move: no forward bonus for pressing on into the wall.
    EXPECT_DOUBLE_EQ(r.terms.forward, r.info.crash ? 0.0 : 0.5);
    for (std::size_t k = 0; k < r.observation.scan.size(); ++k) {
      ASSERT_GE(r.observation.scan[k], env.collision_thresholds()[k]);
    }
  }
  EXPECT_GT(crashes, 20);
}

TEST(NavEnv, ReachingTheGoalAndTheStepLimit) {
  NavEnvConfig c = wall_ahead(true);
  c.start = Pose2{12.0, 10.0, 0.0};
  c.goal = Vec2{13.0, 10.0};
  NavEnv env(c);
  env.reset(0);
  StepResult r;
  for (int i = 0; i < 20 && !env.episode_over(); ++i) r = env.step({0.5, 0.0});
  EXPECT_TRUE(r.info.success);
  EXPECT_EQ(r.terms.success, 1.0);
  EXPECT_TRUE(r.terminated);
  EXPECT_LT(r.info.distance_to_goal, c.goal_tolerance);

  c.max_steps = 5;
  NavEnv limited(c);
  limited.reset(0);
  for (int i = 0; i < 5; ++i) r = limited.step({0.0, 0.3});
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.info.step, 5);
}

TEST(NavEnv, ClippedActionsAreCountedAndNanIsAnError) {
  NavEnv env(wall_ahead(true));
  env.reset(0);
  const StepResult r = env.step({3.0, 0.0});
  EXPECT_TRUE(r.info.action_clipped);
  EXPECT_DOUBLE_EQ(r.observation.velocity.v, 0.5);
  EXPECT_EQ(env.clipped_actions(), 1U);
  EXPECT_THROW(env.step({std::nan(""), 0.0}), std::invalid_argument);
}

TEST(NavEnv, SpacesDescribeShapesAndBounds) {
  NavEnv env(NavEnvConfig{});
  const auto obs = env.observation_space();
  ASSERT_EQ(obs.size(), 3U);
  EXPECT_EQ(obs[0].name, "scan");
  EXPECT_EQ(obs[0].shape, std::vector<int>{512});
  EXPECT_DOUBLE_EQ(obs[0].high[0], 25.0);
  const BoxSpace act = env.action_space();
  EXPECT_EQ(act.low, (std::vector<double>{0.0, -0.64}));
  EXPECT_EQ(act.high, (std::vector<double>{0.5, 0.64}));
}

TEST(NavEnv, DeterministicTrajectoryHash) {
  const std::uint64_t a = episode_hash(NavEnvConfig{}, 7, 300);
  EXPECT_EQ(a, episode_hash(NavEnvConfig{}, 7, 300));
  EXPECT_NE(a, episode_hash(NavEnvConfig{}, 8, 300));
  // Pinned value: a change here means episodes are no longer reproducible across
  // versions. If the change is intended (new world generator, sensor model...),
  // update the constant and say so in the changelog.
  EXPECT_EQ(a, 0xc64670224d9a22dcULL) << std::hex << "actual hash 0x" << a;
}

TEST(NavEnv, AnEpisodeDependsOnItsSeedAloneNotOnTheEpisodesBefore) {
  // `sim` runs its episodes one after another in one env, `eval` each in a fresh
  // copy: episode k must be the same either way.
  NavEnv reused{NavEnvConfig{}};
  for (const std::uint64_t before : {1, 2, 3}) {
    episode_hash(reused, before, 37);
    EXPECT_EQ(episode_hash(reused, 7, 300), episode_hash(NavEnvConfig{}, 7, 300))
        << "after an episode of seed " << before;
  }
}

TEST(NavEnv, FixedMapWithoutRoomForGoalsIsAClearError) {
  OccupancyGrid tiny(GridGeometry{40, 40, 0.05, {0, 0}});  // 2 m: no 10 m goals
  NavEnvConfig c;
  c.world = WorldKind::kFixedMap;
  c.fixed_map = std::make_shared<const OccupancyGrid>(tiny);
  c.max_sampling_attempts = 20;
  NavEnv env(c);
  try {
    env.reset(0);
    ADD_FAILURE() << "a 2 m map gave a 10-20 m goal";
  } catch (const std::runtime_error& e) {
    // The message says which constraint failed, with its numbers.
    const std::string what = e.what();
    EXPECT_NE(what.find("of 20 attempts"), std::string::npos) << what;
    EXPECT_NE(what.find("20 found no free goal 10.0-20.0 m away"), std::string::npos) << what;
  }
  // Two 2.4 x 1.5 m rooms walled apart: a goal 3-6 m away is always in the other
  // room, which no path reaches; the message counts those attempts.
  OccupancyGrid rooms(GridGeometry{100, 30, 0.05, {0, 0}});
  rooms.fill_rect({48, 0}, {52, 29}, OccupancyGrid::kOccupied);
  c.fixed_map = std::make_shared<const OccupancyGrid>(rooms);
  c.min_goal_distance = 3.0;
  c.max_goal_distance = 6.0;
  NavEnv apart(c);
  try {
    apart.reset(0);
    ADD_FAILURE() << "a goal behind a closed wall was accepted";
  } catch (const std::runtime_error& e) {
    std::smatch m;
    const std::string what = e.what();
    ASSERT_TRUE(std::regex_search(what, m, std::regex("([0-9]+) had no path"))) << what;
    EXPECT_GT(std::stoi(m[1].str()), 0) << what;
  }
  NavEnvConfig missing;
  missing.world = WorldKind::kFixedMap;
  EXPECT_THROW(NavEnv{missing}, std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

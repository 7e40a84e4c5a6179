#include "hrlnav/agents/dwa.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "hrlnav/eval/episode.hpp"
#include "support/test_worlds.hpp"

namespace hrlnav {
namespace {

/// A 20 m square room, optionally with a wall segment.
NavEnvConfig room(Pose2 start, Vec2 goal, bool wall) {
  OccupancyGrid g = testing::walled_room(400, 400);
  if (wall) g.fill_rect({200, 120}, {210, 280}, OccupancyGrid::kOccupied);  // x 10-10.5 m, y 6-14 m
  NavEnvConfig c = testing::fixed_episode(std::move(g), start, goal, 600);
  c.goal_tolerance = 0.5;
  return c;
}

TEST(Dwa, ReachesAGoalInAnEmptyRoom) {
  NavEnv env(room({3, 3, 2.0}, {16, 15}, false));
  DwaAgent dwa({}, {env.config().robot, env.config().lidar});
  const EpisodeResult r = run_episode(env, dwa, 1);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << to_string(r.outcome) << " after " << r.steps;
  EXPECT_LT(r.path_length_m, 1.3 * distance({3, 3}, {16, 15}));
}

TEST(Dwa, GoesAroundAWallInFront) {
  NavEnv env(room({6, 10, 0.0}, {15, 10}, true));
  DwaAgent dwa({}, {env.config().robot, env.config().lidar});
  const EpisodeResult r = run_episode(env, dwa, 1);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << to_string(r.outcome) << " after " << r.steps;
}

TEST(Dwa, NeverLeavesTheDynamicWindow) {
  NavEnv env(room({6, 10, 0.0}, {15, 10}, true));
  DwaAgent dwa({}, {env.config().robot, env.config().lidar});
  Observation obs = env.reset(3);
  const RobotConfig& rc = env.config().robot;
  const DwaConfig& c = dwa.config();
  for (int i = 0; i < 300 && !env.episode_over(); ++i) {
    const Twist now = obs.velocity;
    const Twist cmd = dwa.act(obs);
    const auto& w = dwa.last_window();
    ASSERT_GE(cmd.v, w.v_lo - 1e-12);
    ASSERT_LE(cmd.v, w.v_hi + 1e-12);
    ASSERT_GE(cmd.w, w.w_lo - 1e-12);
    ASSERT_LE(cmd.w, w.w_hi + 1e-12);
    // The window itself is what one control period can reach, within the limits.
    ASSERT_LE(std::abs(cmd.v - now.v), c.acc_v * rc.dt + 1e-12);
    ASSERT_LE(std::abs(cmd.w - now.w), c.acc_w * rc.dt + 1e-12);
    ASSERT_GE(cmd.v, rc.v_min);
    ASSERT_LE(cmd.v, rc.v_max);
    ASSERT_LE(std::abs(cmd.w), rc.w_max);
    obs = env.step(cmd).observation;
  }
}

TEST(Dwa, SpecOverridesAndErrors) {
  const DwaConfig c = parse_dwa_config("sim_time=2.5,w_samples=11");
  EXPECT_DOUBLE_EQ(c.sim_time, 2.5);
  EXPECT_EQ(c.w_samples, 11);
  EXPECT_THROW(parse_dwa_config("speed=3"), std::invalid_argument);
  EXPECT_THROW(parse_dwa_config("sim_time=fast"), std::invalid_argument);
  EXPECT_THROW(parse_dwa_config("sim_time=-1"), std::invalid_argument);
  EXPECT_THROW(parse_dwa_config("sim_time=nan"), std::invalid_argument);
  EXPECT_THROW(parse_dwa_config("sim_step=1e-9"), std::invalid_argument);  // a billion rollout steps per sample
  EXPECT_THROW(parse_dwa_config("v_samples=1e9"), std::invalid_argument);
  EXPECT_THROW(parse_dwa_config("sim_time"), std::invalid_argument);
  EXPECT_EQ(make_agent("dwa:sim_time=2")->spec(), "dwa:sim_time=2");
}

}  // namespace
}  // namespace hrlnav

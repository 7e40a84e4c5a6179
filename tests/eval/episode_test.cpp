#include "hrlnav/eval/episode.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "hrlnav/crowd/pedestrians.hpp"
#include "support/test_worlds.hpp"

namespace hrlnav {
namespace {

NavEnvConfig open_room(Pose2 start, Vec2 goal) { return testing::fixed_episode(testing::walled_room(400, 400), start, goal); }

TEST(RunEpisode, StraightReachesAGoalInAnEmptyRoom) {
  NavEnv env(open_room({3, 3, 0}, {15, 12}));
  StraightAgent agent{RobotConfig{}};
  int observed = 0;
  const EpisodeResult r = run_episode(env, agent, 1, [&](const NavEnv&, const StepResult*) { ++observed; });
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(observed, r.steps + 1);
  EXPECT_NEAR(r.time_s, 0.2 * r.steps, 1e-12);
  EXPECT_GT(r.path_length_m, 14.5);  // at least the straight line, minus the tolerance
  EXPECT_LT(r.path_length_m, 16.5);
}

TEST(RunEpisode, IdleTimesOut) {
  NavEnv env(open_room({3, 3, 0}, {15, 12}));
  IdleAgent agent;
  const EpisodeResult r = run_episode(env, agent, 1);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.steps, 300);
  EXPECT_EQ(r.path_length_m, 0.0);
}

TEST(RunEpisode, DrivingIntoAStandingPedestrianIsACollision) {
  PedestrianConfig pc;
  pc.scripted = {{{8.0, 3.0}, {8.0, 3.0}, 0.0}};  // stands still in the robot's way
  pc.legs_fraction = 0.0;
  NavEnv env(open_room({3, 3, 0}, {15, 3}), std::make_unique<Pedestrians>(pc));
  StraightAgent agent{RobotConfig{}};
  const EpisodeResult r = run_episode(env, agent, 2);
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_LT(env.pose().x, 8.0);
  EXPECT_STREQ(to_string(r.outcome), "collision");
}

}  // namespace
}  // namespace hrlnav

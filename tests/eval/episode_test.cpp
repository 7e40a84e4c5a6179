#include "hrlnav/eval/episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numbers>

#include "hrlnav/crowd/pedestrians.hpp"
#include "support/test_worlds.hpp"

namespace hrlnav {
namespace {

NavEnvConfig open_room(Pose2 start, Vec2 goal) {
  return testing::fixed_episode(testing::walled_room(400, 400), start, goal);
}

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

/// The 20 m room with a wall across it from the left side to x = 14 m (y = 9.8-10.2):
/// the goal straight above the start is reached only round the wall's right end.
NavEnvConfig room_with_long_wall() {
  OccupancyGrid map = testing::walled_room(400, 400);
  map.fill_rect({0, 196}, {279, 204}, OccupancyGrid::kOccupied);
  NavEnvConfig config = testing::fixed_episode(std::move(map), {3, 5, 0}, {3, 15}, 600);
  config.cost_map.inflation_radius = 1.2;  // room for the 1.2 m wide footprint to turn
  return config;
}

TEST(RunEpisode, ARouteGuideLeadsRoundAWallThatStopsTheBareAgent) {
  NavEnv bare(room_with_long_wall());
  StraightAgent agent{RobotConfig{}};
  EXPECT_EQ(run_episode(bare, agent, 3).outcome, Outcome::kCollision);

  NavEnv guided(room_with_long_wall());
  const EpisodeResult r = run_episode(guided, agent, 3, {}, RouteGuideConfig{});
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_GT(r.path_length_m, 2 * 11.0);  // up to the wall's end (x = 14 m) and back
  double max_x = 0.0;
  for (const Vec2 p : guided.trail()) max_x = std::max(max_x, p.x);
  EXPECT_GT(max_x, 14.0);
}

TEST(AimAt, GivesTheTargetsDistanceAndBearingInTheRobotFrame) {
  Observation obs;
  aim_at(obs, {1.0, 1.0, std::numbers::pi / 2}, {1.0, 4.0});  // straight ahead, 3 m
  EXPECT_NEAR(obs.goal_distance, 3.0, 1e-12);
  EXPECT_NEAR(obs.goal_angle, 0.0, 1e-12);
  aim_at(obs, {1.0, 1.0, std::numbers::pi / 2}, {3.0, 1.0});  // to the right
  EXPECT_NEAR(obs.goal_distance, 2.0, 1e-12);
  EXPECT_NEAR(obs.goal_angle, -std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace hrlnav

namespace hrlnav {
namespace {

/// The poses of the robot and the people over an episode of `agent` with `seed`.
std::vector<Vec2> course(NavEnv& env, Agent& agent, std::uint64_t seed) {
  std::vector<Vec2> out;
  run_episode(env, agent, seed, [&](const NavEnv& e, const StepResult*) {
    out.push_back(e.pose().position());
    for (const Circle& b : e.population()->bodies()) out.push_back(b.center);
  });
  return out;
}

TEST(RunEpisode, AnEpisodeDoesNotDependOnTheOneBeforeItInTheSameEnvironment) {
  // Walking people and a robot that drives at them: an episode in a reused
  // environment is the one a fresh environment gives for its seed, however long
  // the episode before it ran.
  PedestrianConfig pc;
  pc.scripted = {{{12.0, 2.0}, {12.0, 8.0}, 0.4}, {{6.0, 8.0}, {14.0, 2.0}, 0.5}, {{16.0, 5.0}, {4.0, 5.0}, 0.3}};
  StraightAgent agent{RobotConfig{}};
  for (const int steps : {5, 40, 150}) {
    const NavEnvConfig config = testing::fixed_episode(testing::walled_room(400, 200), {2, 5, 0}, {18, 5}, steps);
    NavEnv fresh(config, std::make_unique<Pedestrians>(pc));
    NavEnv reused(config, std::make_unique<Pedestrians>(pc));
    course(reused, agent, 3);
    EXPECT_EQ(course(reused, agent, 11), course(fresh, agent, 11)) << "episodes of up to " << steps << " steps";
  }
}

}  // namespace
}  // namespace hrlnav

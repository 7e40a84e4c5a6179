#include "hrlnav/crowd/pedestrians.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>

#include <cmath>
#include <memory>

#include "hrlnav/map/procedural_worlds.hpp"
#include "support/crowd_checks.hpp"

namespace hrlnav {
namespace {

using testing::disc_hits_wall;
using testing::indoor_world;

TEST(Pedestrians, SpawnAwayFromTheRobotAndWalls) {
  const auto world = indoor_world(1);
  PedestrianConfig pc;
  Pedestrians peds(pc);
  Rng rng(2);
  const Vec2 robot =
      world->cost_map.geometry().cell_center(world->cost_map.geometry().cell_of(world->cost_map.free_cells()[0]));
  peds.reset(*world, {robot.x, robot.y, 0}, rng);
  ASSERT_GE(peds.people().size(), 5U);
  ASSERT_LE(peds.people().size(), 15U);
  int legs = 0;
  for (const auto& p : peds.people()) {
    EXPECT_GE(distance(p.position, robot), pc.spawn_min_robot_distance);
    EXPECT_FALSE(disc_hits_wall(*world->map, p.position, peds.radius()));
    EXPECT_GE(distance(p.route_goal, p.position), pc.min_goal_distance);
    legs += p.legs ? 1 : 0;
  }
  const DynamicObstacles seen = peds.obstacles();
  EXPECT_EQ(seen.circles.size(), 2U * static_cast<std::size_t>(legs));
  EXPECT_EQ(seen.boxes.size(), peds.people().size() - static_cast<std::size_t>(legs));
}

TEST(Pedestrians, ThoseSentTowardTheRobotWalkAtItFromAfar) {
  const auto world = indoor_world(1);
  const Vec2 robot =
      world->cost_map.geometry().cell_center(world->cost_map.geometry().cell_of(world->cost_map.free_cells()[0]));
  const auto toward = [&](double share, std::uint64_t seed) {
    PedestrianConfig pc;
    pc.min_count = pc.max_count = 20;
    pc.toward_robot_share = share;
    Pedestrians peds(pc);
    Rng rng(seed);
    peds.reset(*world, {robot.x, robot.y, 0}, rng);
    EXPECT_EQ(peds.people().size(), 20U);
    int n = 0;
    for (const auto& p : peds.people()) {
      if (distance(p.route_goal, robot) > 1e-9) continue;
      ++n;
      EXPECT_GE(distance(p.position, robot), pc.min_goal_distance) << "from afar";
      EXPECT_LT(distance(p.waypoints.back(), robot), 1e-9) << "the route ends at the robot";
    }
    return n;
  };
  EXPECT_EQ(toward(1.0, 2), 20);
  EXPECT_EQ(toward(0.0, 2), 0);
  const int some = toward(0.5, 3);
  EXPECT_GT(some, 2);
  EXPECT_LT(some, 18);
  PedestrianConfig bad;
  bad.toward_robot_share = 1.5;
  EXPECT_THROW(Pedestrians{bad}, std::invalid_argument);
}

/// The tests every crowd model must pass (the hard rules on top of it hold whatever it asks).
class EveryCrowdModel : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Pedestrians, EveryCrowdModel, ::testing::ValuesIn(kCrowdModelNames),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST_P(EveryCrowdModel, DenseCrowdNeverEntersWallsOrEachOtherAndKeepsWalking) {
  testing::expect_dense_crowd_keeps_clear_and_walks(make_crowd_model(GetParam()));
}

TEST(Pedestrians, ScriptedRouteGoesThereAndBack) {
  OccupancyGrid g(GridGeometry{400, 100, 0.05, {0, 0}});  // a 20 m x 5 m hall
  g.fill_rect({0, 0}, {399, 1}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 98}, {399, 99}, OccupancyGrid::kOccupied);
  auto world = std::make_shared<const World>(std::make_shared<const OccupancyGrid>(g), CostMapConfig{0.25, 0.5});
  PedestrianConfig pc;
  pc.scripted = {{{2.0, 2.5}, {18.0, 2.5}, 0.5}};
  Pedestrians peds(pc);
  Rng rng(1);
  peds.reset(*world, {10.0, 10.0, 0.0}, rng);
  double max_x = 0;
  for (int s = 0; s < 200; ++s) {  // 40 s: 16 m out at 0.5 m/s, then back
    peds.step(*world, {-50.0, -50.0, 0.0}, 0.2, rng);
    max_x = std::max(max_x, peds.people()[0].position.x);
  }
  EXPECT_GT(max_x, 17.0);
  EXPECT_LT(peds.people()[0].position.x, 17.0);  // turned back towards the start
  EXPECT_LT(peds.people()[0].velocity.x, 0.0);
}

TEST_P(EveryCrowdModel, GiveWayToTheRobot) {
  OccupancyGrid g(GridGeometry{400, 200, 0.05, {0, 0}});
  auto world = std::make_shared<const World>(std::make_shared<const OccupancyGrid>(g), CostMapConfig{0.25, 0.5});
  PedestrianConfig pc;
  pc.scripted = {{{15.0, 5.0}, {1.0, 5.0}, 0.6}};
  Pedestrians peds(pc, make_crowd_model(GetParam()));
  Rng rng(1);
  Pose2 robot{3.0, 5.0, 0.0};
  peds.reset(*world, robot, rng);
  double min_gap = 1e9;
  for (int s = 0; s < 100; ++s) {
    robot.x += 0.5 * 0.2;  // the robot drives straight at the pedestrian
    peds.step(*world, robot, 0.2, rng);
    const Circle robot_disc = bounding_circle(OrientedBox{robot, RobotConfig{}.body});
    min_gap =
        std::min(min_gap, distance(peds.people()[0].position, robot_disc.center) - robot_disc.radius - peds.radius());
  }
  EXPECT_GT(min_gap, -0.05);
}

/// Smallest gap between the person's disc and the standing robot's collision
/// footprint while they walk from one side of it to the other, and how far they get.
struct PastTheRobot {
  double min_gap = 1e9;
  double farthest_y = 0.0;
};
PastTheRobot walk_past_a_standing_robot(bool keep_out, const std::string& model = "orca") {
  OccupancyGrid g(GridGeometry{400, 200, 0.05, {0, 0}});
  auto world = std::make_shared<const World>(std::make_shared<const OccupancyGrid>(g), CostMapConfig{0.25, 0.5});
  PedestrianConfig pc;
  pc.scripted = {{{5.0, 1.0}, {5.0, 9.0}, 0.3}};  // straight across the robot's nose
  pc.keep_out_of_robot = keep_out;
  Pedestrians peds(pc, make_crowd_model(model));
  Rng rng(1);
  const Pose2 robot{5.0, 5.0, 0.0};
  peds.reset(*world, robot, rng);
  PastTheRobot out;
  for (int s = 0; s < 300; ++s) {  // 60 s: 8 m at 0.3 m/s take 27 s, the way round longer
    peds.step(*world, robot, 0.2, rng);
    const Vec2 local = robot.inverse_transform(peds.people()[0].position);
    out.farthest_y = std::max(out.farthest_y, peds.people()[0].position.y);
    out.min_gap = std::min(out.min_gap, distance_to_rect(local, RobotConfig{}.collision) - peds.radius());
  }
  return out;
}

TEST_P(EveryCrowdModel, NeverStepIntoAStandingRobotsCollisionFootprintAndGetPastIt) {
  const PastTheRobot polite = walk_past_a_standing_robot(true, GetParam());
  EXPECT_GE(polite.min_gap, PedestrianConfig{}.robot_keep_out_margin - 1e-9) << "and a margin for the scan's noise";
  EXPECT_GT(polite.farthest_y, 8.0) << "slid round the robot instead of waiting in front of it";
  // Without the rule ORCA alone grazes the footprint's corner.
  if (GetParam() == "orca") EXPECT_LT(walk_past_a_standing_robot(false).min_gap, 0.0);
}

/// A person walking along a 1.8 m corridor (as wide as a door) towards a robot that
/// stands in it, blocking it: the y of where they are after 60 s.
double blocked_in_a_narrow_corridor(bool turn_back) {
  OccupancyGrid g(GridGeometry{400, 100, 0.05, {0, 0}});
  g.fill_rect({0, 0}, {399, 31}, OccupancyGrid::kOccupied);   // walls below y = 1.6 m
  g.fill_rect({0, 68}, {399, 99}, OccupancyGrid::kOccupied);  // and above y = 3.4 m
  auto world = std::make_shared<const World>(std::make_shared<const OccupancyGrid>(g), CostMapConfig{0.25, 0.3});
  PedestrianConfig pc;
  pc.scripted = {{{2.0, 2.5}, {18.0, 2.5}, 0.5}};
  pc.turn_back_when_stuck = turn_back;
  pc.preferred_jitter = 0.0;
  Pedestrians peds(pc);
  Rng rng(1);
  const Pose2 robot{10.0, 2.5, std::numbers::pi};  // facing them, in the middle of the corridor
  peds.reset(*world, robot, rng);
  double x_min_after_blocked = 1e9;
  for (int s = 0; s < 300; ++s) {
    peds.step(*world, robot, 0.2, rng);
    if (s > 150) x_min_after_blocked = std::min(x_min_after_blocked, peds.people()[0].position.x);
  }
  return x_min_after_blocked;
}

TEST(Pedestrians, AScriptedPersonBlockedForGoodTurnsBackInsteadOfStandingThere) {
  // The robot stands at x = 10 m; the person gets within a metre or so of it, waits
  // the stuck time (8 s) and walks back towards x = 2 m.
  EXPECT_LT(blocked_in_a_narrow_corridor(true), 5.0);
  // By default they plan the same route again and stand in front of it.
  EXPECT_GT(blocked_in_a_narrow_corridor(false), 7.0);
}

TEST(Pedestrians, BadConfigIsRejected) {
  PedestrianConfig bad;
  bad.min_count = 5;
  bad.max_count = 2;
  EXPECT_THROW(Pedestrians{bad}, std::invalid_argument);
  PedestrianConfig bad_speed;
  bad_speed.min_speed = -1;
  EXPECT_THROW(Pedestrians{bad_speed}, std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

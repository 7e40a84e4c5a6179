#include "hrlnav/agents/back_up_recovery.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "hrlnav/agents/deployment_layers.hpp"
#include "support/box_scans.hpp"
#include "support/constant_agent.hpp"
#include "support/validation_error.hpp"

namespace hrlnav {
namespace {

using testing::ConstantAgent;
using testing::scan_inside;
using testing::seeing;

/// A base that may back up at 0.2 m/s (the paper's robot may not).
RobotConfig reversing_robot() {
  RobotConfig r;
  r.reverse_max = 0.2;
  return r;
}

const LidarConfig kLidar{};
const AgentContext kContext{reversing_robot(), kLidar};
const std::vector<float> kOpen(static_cast<std::size_t>(kLidar.rays), static_cast<float>(kLidar.max_range));

BackUpRecoveryAgent recovering(Twist proposal, const BackUpConfig& config = {}) {
  return BackUpRecoveryAgent(std::make_unique<ConstantAgent>(proposal), config, kContext);
}

/// Steps the agent `n` times with the robot standing (velocity 0) and the goal at `bearing`.
void stand(BackUpRecoveryAgent& agent, int n, const std::vector<float>& scan, double bearing = 0.0) {
  for (int i = 0; i < n; ++i) agent.act(seeing(scan, 5.0, bearing));
}

/// A wall `gap` metres beyond the collision footprint's front, open elsewhere.
std::vector<float> wall_ahead(double gap) {
  return scan_inside({-10.0, kContext.robot.collision.x_max + gap, -10.0, 10.0});
}

TEST(BackUpRecovery, BacksUpItsDistanceAfterStandingStillAndHandsBack) {
  // The wrapped agent stands before a wall 0.3 m ahead (a shield stopping it): 10
  // steps of 0.2 s standing are the 2 s window; then it backs up 0.5 m at 0.2 m/s
  // (13 steps of 0.04 m), turning towards the goal 1 rad to the left at 0.3 rad/s.
  BackUpRecoveryAgent agent = recovering({0.0, 0.0});
  stand(agent, 9, wall_ahead(0.3), 1.0);
  EXPECT_EQ(agent.recoveries(), 0) << "not yet a full window";
  double backed = 0.0;
  Twist applied{};
  for (int i = 0; i < 20; ++i) {
    applied = agent.act(seeing(wall_ahead(0.3), 5.0, 1.0, applied));
    if (!agent.backing()) break;
    EXPECT_DOUBLE_EQ(applied.v, -0.2);
    EXPECT_DOUBLE_EQ(applied.w, 0.3);
    backed += -applied.v * kContext.robot.dt;
  }
  EXPECT_EQ(agent.recoveries(), 1);
  EXPECT_EQ(agent.backing_steps(), 13);
  EXPECT_NEAR(backed, 0.52, 1e-9);
  EXPECT_EQ(applied, (Twist{0.0, 0.0})) << "handed back: the agent's own command";
  // The wrapped agent was asked every step: 9 + 13 + 1.
  EXPECT_EQ(agent.explanation()->values.at(0), 23.0);
  agent.reset(3);
  EXPECT_EQ(agent.recoveries(), 0);
  EXPECT_EQ(agent.backing_steps(), 0);
}

TEST(BackUpRecovery, BacksUpAgainAfterEachFurtherWindowStuck) {
  BackUpRecoveryAgent agent = recovering({0.0, 0.0});
  stand(agent, 10, wall_ahead(0.1));
  ASSERT_TRUE(agent.backing());
  stand(agent, 12, wall_ahead(0.1));  // the rest of the back-up: 13 steps
  ASSERT_TRUE(agent.backing());
  stand(agent, 9, wall_ahead(0.1));
  EXPECT_FALSE(agent.backing());
  EXPECT_EQ(agent.recoveries(), 1) << "a full window from the hand-back first";
  stand(agent, 1, wall_ahead(0.1));
  EXPECT_EQ(agent.recoveries(), 2);
  EXPECT_TRUE(agent.backing());
  EXPECT_EQ(agent.backing_steps(), 14);
}

/// A wall 1.8 m ahead of the robot and, with `someone`, a person 1.2 m ahead (the
/// five rays straight ahead end there): what a robot sees that stands in front of
/// someone who steps about.
std::vector<float> person_ahead(bool someone) {
  std::vector<float> scan = scan_inside({-10.0, 1.8, -10.0, 10.0});
  if (someone) {
    for (std::size_t i = 254; i <= 258; ++i) scan[i] = 1.2F;  // ray 256 points straight ahead
  }
  return scan;
}

TEST(BackUpRecovery, GivesSomeoneMovingInFrontTimeToWalkRoundBeforeBackingUp) {
  // people_wait_s = 4: standing 2 s (10 steps) before someone who moves is not yet
  // stuck; it backs up after 4 s (20 steps) if they are still in the way.
  BackUpRecoveryAgent agent = recovering({0.0, 0.0}, {.people_wait_s = 4.0});
  stand(agent, 1, person_ahead(false));  // at rest: the reference scan
  for (int i = 1; i < 19; ++i) {
    stand(agent, 1, person_ahead(i % 2 == 1));  // stepping into and out of the way
    EXPECT_FALSE(agent.backing()) << "step " << i;
  }
  EXPECT_EQ(agent.people_waits(), 1);
  EXPECT_EQ(agent.recoveries(), 0);
  stand(agent, 1, person_ahead(true));
  EXPECT_TRUE(agent.backing());
  EXPECT_EQ(agent.recoveries(), 1);
  agent.reset(1);
  EXPECT_EQ(agent.people_waits(), 0);
}

TEST(BackUpRecovery, BacksUpFromWhatDoesNotMoveAfterTheShortWindowEvenWhenWaitingForPeople) {
  BackUpRecoveryAgent agent = recovering({0.0, 0.0}, {.people_wait_s = 4.0});
  stand(agent, 9, person_ahead(true));  // someone standing stock-still is a jamb to it
  EXPECT_FALSE(agent.backing());
  stand(agent, 1, person_ahead(true));
  EXPECT_TRUE(agent.backing());
  EXPECT_EQ(agent.people_waits(), 0);
  // Without people_wait_s the one who steps about is backed away from at 2 s too.
  BackUpRecoveryAgent impatient = recovering({0.0, 0.0});
  for (int i = 0; i < 10; ++i) stand(impatient, 1, person_ahead(i % 2 == 1));
  EXPECT_TRUE(impatient.backing());
}

TEST(BackUpRecovery, SomeoneWhoMovedBeforeTheRobotCameToRestDoesNotCount) {
  // The robot drives (0.5 m/s) while the scan changes, then stops before a still scene:
  // a new reference is taken when it moves, so it backs up after the short window.
  BackUpRecoveryAgent agent = recovering({0.0, 0.0}, {.people_wait_s = 4.0});
  for (int i = 0; i < 5; ++i) agent.act(seeing(person_ahead(i % 2 == 1), 5.0, 0.0, {0.5, 0.0}));
  stand(agent, 10, person_ahead(false));
  EXPECT_TRUE(agent.backing());
  EXPECT_EQ(agent.people_waits(), 0);
}

TEST(BackUpRecovery, LeavesAMovingOrTurningRobotToTheAgent) {
  BackUpRecoveryAgent driving = recovering({0.3, 0.0});
  for (int i = 0; i < 30; ++i) EXPECT_EQ(driving.act(seeing(kOpen, 5.0, 0.0, {0.3, 0.0})), (Twist{0.3, 0.0}));
  BackUpRecoveryAgent turning = recovering({0.0, 0.5});
  for (int i = 0; i < 30; ++i) turning.act(seeing(kOpen, 5.0, 0.0, {0.0, 0.5}));
  // Creeping: 0.02 m/s moves 0.04 m in 2 s, under the 0.05 m that counts as moving.
  BackUpRecoveryAgent creeping = recovering({0.02, 0.0});
  for (int i = 0; i < 10; ++i) creeping.act(seeing(kOpen, 5.0, 0.0, {0.02, 0.0}));
  EXPECT_EQ(driving.recoveries() + turning.recoveries(), 0);
  EXPECT_EQ(creeping.recoveries(), 1);
}

TEST(BackUpRecovery, DoesNotBackIntoAWallBehind) {
  // A wall 5 cm behind the collision footprint, the sides open: no room to back up,
  // so the agent's command goes through and the recovery is given up.
  const RobotConfig& rc = kContext.robot;
  const std::vector<float> scan = scan_inside({rc.collision.x_min - 0.05, 10.0, -10.0, 10.0});
  BackUpRecoveryAgent agent = recovering({0.0, 0.0});
  stand(agent, 10, scan);
  EXPECT_EQ(agent.recoveries(), 1);
  EXPECT_FALSE(agent.backing());
  EXPECT_EQ(agent.backing_steps(), 0);
  // A wall 0.6 m behind: the first steps back are clear (turning as they go), until
  // the rollout would come within the margin.
  const std::vector<float> room = scan_inside({rc.collision.x_min - 0.6, 10.0, -10.0, 10.0});
  BackUpRecoveryAgent roomy = recovering({0.0, 0.0});
  stand(roomy, 10, room);
  EXPECT_TRUE(roomy.backing());
}

TEST(BackUpRecovery, TurnsTheOtherWayWhereTurningTowardsTheGoalOrStraightBackIsBlocked) {
  // A post 0.25 m behind the footprint's rear edge, left of its middle, the goal to
  // the left: backing straight or turning left brings the rear edge within the
  // margin of it; backing while turning right swings it clear.
  const Lidar lidar(kLidar);
  const Vec2 post{-0.95, 0.45};
  std::vector<float> scan = kOpen;
  const double bearing = std::atan2(post.y, post.x);
  int nearest = 0;
  for (int i = 0; i < lidar.rays(); ++i) {
    if (std::abs(wrap_angle(lidar.angle(i) - bearing)) < std::abs(wrap_angle(lidar.angle(nearest) - bearing)))
      nearest = i;
  }
  scan[static_cast<std::size_t>(nearest)] = static_cast<float>(std::hypot(post.x, post.y));
  FootprintRollout rollout(kContext.robot, kLidar);
  rollout.set_scan(scan, 3.0);
  const RobotConfig& rc = kContext.robot;
  const double required = rollout.required_clearance(rc.collision, 0.1);
  ASSERT_FALSE(rollout.keeps_clear({-0.2, 0.0}, 1.0, rc.dt, rc.collision, required));
  ASSERT_FALSE(rollout.keeps_clear({-0.2, 0.3}, 1.0, rc.dt, rc.collision, required));
  ASSERT_TRUE(rollout.keeps_clear({-0.2, -0.3}, 1.0, rc.dt, rc.collision, required));
  BackUpRecoveryAgent agent = recovering({0.0, 0.0});
  stand(agent, 9, scan, 1.0);
  EXPECT_EQ(agent.act(seeing(scan, 5.0, 1.0)), (Twist{-0.2, -0.3}));
}

TEST(BackUpRecovery, NeedsABaseThatMayBackUp) {
  const AgentContext paper_robot{RobotConfig{}, kLidar};
  try {
    BackUpRecoveryAgent(std::make_unique<ConstantAgent>(Twist{}), {}, paper_robot);
    FAIL() << "accepted a robot with reverse_max 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reverse_max"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(BackUpRecoveryAgent(std::make_unique<ConstantAgent>(Twist{}), {.speed = 0.1}, kContext));
  EXPECT_THROW(BackUpRecoveryAgent(std::make_unique<ConstantAgent>(Twist{}), {.speed = 0.3}, kContext),
               std::invalid_argument);
  EXPECT_THROW(BackUpRecoveryAgent(nullptr, {}, kContext), std::invalid_argument);
}

TEST(BackUpRecovery, RefusesAMalformedConfigNamingTheField) {
  const auto field_of = [](const BackUpConfig& c) { return testing::validation_error(c); };
  EXPECT_NE(field_of({.stuck_time_s = 0.0}).find("stuck_time_s"), std::string::npos);
  EXPECT_NE(field_of({.stuck_distance_m = -1.0}).find("stuck_distance_m"), std::string::npos);
  EXPECT_NE(field_of({.speed = std::numeric_limits<double>::quiet_NaN()}).find("speed"), std::string::npos);
  EXPECT_NE(field_of({.distance_m = 0.0}).find("distance_m"), std::string::npos);
  EXPECT_NE(field_of({.turn_rate = -0.1}).find("turn_rate"), std::string::npos);
  EXPECT_NE(field_of({.margin_m = -0.1}).find("margin_m"), std::string::npos);
  EXPECT_NE(field_of({.people_wait_s = -1.0}).find("people_wait_s"), std::string::npos);
  EXPECT_NE(field_of({.people_wait_s = 1.0}).find("people_wait_s"), std::string::npos) << "shorter than stuck_time_s";
  EXPECT_NE(field_of({.people = {.change_m = 0.0}}).find("change_m"), std::string::npos);
  EXPECT_EQ(field_of({}), "accepted");
}

TEST(DeploymentLayers, PutTheBackUpOutsideTheShieldWithTheShieldsMargin) {
  DeploymentLayers layers;
  layers.rotation_shim = RotationShimConfig{};
  layers.shield = SafetyShieldConfig{.margin_m = 0.15};
  layers.back_up = BackUpConfig{.margin_m = 0.05};
  const std::unique_ptr<Agent> all = with_layers(std::make_unique<ConstantAgent>(Twist{}), layers, kContext);
  const auto* back_up = dynamic_cast<const BackUpRecoveryAgent*>(all.get());
  ASSERT_NE(back_up, nullptr) << "outermost: it takes over only once everything inside stands";
  EXPECT_DOUBLE_EQ(back_up->config().margin_m, 0.15);
  ASSERT_NE(dynamic_cast<const ShieldedAgent*>(back_up->wrapped()), nullptr);
  ASSERT_NE(find_layer<RotationShimAgent>(*all), nullptr);
  const std::unique_ptr<Agent> copy = all->clone();
  ASSERT_NE(find_layer<BackUpRecoveryAgent>(*copy), nullptr);
  layers.shield.reset();
  const std::unique_ptr<Agent> alone = with_layers(std::make_unique<ConstantAgent>(Twist{}), layers, kContext);
  EXPECT_DOUBLE_EQ(find_layer<BackUpRecoveryAgent>(*alone)->config().margin_m, 0.05);
}

}  // namespace
}  // namespace hrlnav

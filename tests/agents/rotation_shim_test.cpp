#include "hrlnav/agents/rotation_shim.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hrlnav/agents/deployment_layers.hpp"
#include "hrlnav/agents/safety_shield.hpp"
#include "support/box_scans.hpp"
#include "support/constant_agent.hpp"
#include "support/validation_error.hpp"

namespace hrlnav {
namespace {

using testing::ConstantAgent;
using testing::scan_inside;
using testing::seeing;

const RobotConfig kRobot{};
const LidarConfig kLidar{};
const AgentContext kContext{kRobot, kLidar};

const std::vector<float> kOpen(static_cast<std::size_t>(kLidar.rays), static_cast<float>(kLidar.max_range));

RotationShimAgent shimmed(Twist proposal, const RotationShimConfig& config = {}) {
  return RotationShimAgent(std::make_unique<ConstantAgent>(proposal), config, kContext);
}

TEST(RotationShim, TurnsInPlaceTowardsAGoalBehindAndHandsBackOnceFacingIt) {
  RotationShimAgent agent = shimmed({0.5, 0.0});
  // Goal 2 rad to the left, then to the right: a turn in place its way.
  Twist cmd = agent.act(seeing(kOpen, 5.0, 2.0));
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_GT(cmd.w, 0.0);
  EXPECT_TRUE(agent.turning());
  cmd = agent.act(seeing(kOpen, 5.0, -2.0));
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_LT(cmd.w, 0.0);
  // Hysteresis: between the stop and start angles it keeps turning ...
  cmd = agent.act(seeing(kOpen, 5.0, -0.6));
  EXPECT_LT(cmd.w, 0.0);
  // ... until the goal is within the stop angle; then the policy drives.
  cmd = agent.act(seeing(kOpen, 5.0, -0.2));
  EXPECT_EQ(cmd, (Twist{0.5, 0.0}));
  EXPECT_FALSE(agent.turning());
  // And a goal between the two angles does not start a turn.
  cmd = agent.act(seeing(kOpen, 5.0, 0.6));
  EXPECT_EQ(cmd, (Twist{0.5, 0.0}));
  EXPECT_EQ(agent.turns(), 3);
  // The wrapped agent was asked every step (its explanation is of the last one).
  ASSERT_TRUE(agent.explanation());
  EXPECT_EQ(agent.explanation()->values.at(0), 5.0);
}

TEST(RotationShim, LeavesTheGoalNearbyToThePolicy) {
  RotationShimAgent agent = shimmed({0.3, 0.1});
  EXPECT_EQ(agent.act(seeing(kOpen, 0.3, 3.0)), (Twist{0.3, 0.1}));
  EXPECT_EQ(agent.turns(), 0);
}

TEST(RotationShim, DoesNotTurnWhereTheFootprintWouldSwingIntoAWall) {
  // Walls 5 cm beside the collision footprint's sides and behind it: a turn in place
  // swings its corners into them, so the policy's (straight) command goes through.
  const std::vector<float> scan =
      scan_inside({kRobot.collision.x_min - 0.05, 10.0, kRobot.collision.y_min - 0.05, kRobot.collision.y_max + 0.05});
  RotationShimAgent agent = shimmed({0.4, 0.0});
  EXPECT_EQ(agent.act(seeing(scan, 5.0, std::numbers::pi - 0.1)), (Twist{0.4, 0.0}));
  EXPECT_FALSE(agent.turning());
}

TEST(RotationShim, TurnsTowardsTheGoalWhenThePolicyIsBlockedFacingPastIt) {
  // A wall 0.45 m beyond the footprint's front, room on the sides and behind: a
  // second at full speed would hit it, a turn in place keeps 0.15 m from it (the
  // front corners swing out to 0.9 m). The goal lies 0.6 rad to the right, inside
  // the start angle: the shim turns (only with turn_when_blocked).
  const std::vector<float> scan = scan_inside({-5.0, kRobot.collision.x_max + 0.45, -5.0, 5.0});
  RotationShimAgent agent = shimmed({0.5, 0.0});
  const Twist cmd = agent.act(seeing(scan, 4.0, -0.6));
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_LT(cmd.w, 0.0);
  RotationShimAgent plain = shimmed({0.5, 0.0}, {.turn_when_blocked = false});
  EXPECT_EQ(plain.act(seeing(scan, 4.0, -0.6)), (Twist{0.5, 0.0}));
  // Unblocked, the same bearing is left to the policy.
  RotationShimAgent fresh = shimmed({0.5, 0.0});
  EXPECT_EQ(fresh.act(seeing(kOpen, 4.0, -0.6)), (Twist{0.5, 0.0}));
}

TEST(RotationShim, IsFoundBehindAShieldAndResetsItsCount) {
  ShieldedAgent agent(std::make_unique<RotationShimAgent>(std::make_unique<ConstantAgent>(Twist{0.5, 0.0}),
                                                          RotationShimConfig{}, kContext),
                      SafetyShieldConfig{}, kContext);
  const auto* shim = find_layer<RotationShimAgent>(agent);
  ASSERT_NE(shim, nullptr);
  EXPECT_EQ(find_layer<ShieldedAgent>(agent), &agent);
  EXPECT_EQ(find_layer<ConstantAgent>(agent)->spec(), "constant");
  agent.act(seeing(kOpen, 5.0, 2.5));
  EXPECT_EQ(shim->turns(), 1);
  const std::unique_ptr<Agent> copy = agent.clone();
  ASSERT_NE(find_layer<RotationShimAgent>(*copy), nullptr);
  EXPECT_EQ(find_layer<RotationShimAgent>(*copy)->turns(), 1);
  agent.reset(7);
  EXPECT_EQ(shim->turns(), 0);
  EXPECT_EQ(find_layer<RotationShimAgent>(*copy)->turns(), 1) << "the copy is independent";
}

TEST(DeploymentLayers, PutTheShimInsideTheShieldWithTheShieldsMargin) {
  const std::unique_ptr<Agent> bare = with_layers(std::make_unique<ConstantAgent>(Twist{0.5, 0.0}), {}, kContext);
  EXPECT_EQ(bare->wrapped(), nullptr) << "no layers: the agent itself";
  const std::unique_ptr<Agent> both =
      with_layers(std::make_unique<ConstantAgent>(Twist{0.5, 0.0}),
                  {RotationShimConfig{.margin_m = 0.05}, SafetyShieldConfig{.margin_m = 0.15}}, kContext);
  const auto* shield = dynamic_cast<const ShieldedAgent*>(both.get());
  ASSERT_NE(shield, nullptr) << "the shield is outermost: it vets the shim's turns";
  const auto* shim = dynamic_cast<const RotationShimAgent*>(shield->wrapped());
  ASSERT_NE(shim, nullptr);
  EXPECT_DOUBLE_EQ(shim->config().margin_m, 0.15);
  EXPECT_EQ(shim->wrapped()->spec(), "constant");
  const std::unique_ptr<Agent> shim_only = with_layers(std::make_unique<ConstantAgent>(Twist{}),
                                                       {RotationShimConfig{.margin_m = 0.05}, std::nullopt}, kContext);
  EXPECT_DOUBLE_EQ(find_layer<RotationShimAgent>(*shim_only)->config().margin_m, 0.05);
  EXPECT_THROW(with_layers(std::make_unique<ConstantAgent>(Twist{}),
                           {std::nullopt, SafetyShieldConfig{.margin_m = -1.0}}, kContext),
               std::invalid_argument);
}

TEST(RotationShim, RefusesAMalformedConfigNamingTheField) {
  const auto field_of = [](const RotationShimConfig& c) { return testing::validation_error(c); };
  EXPECT_NE(field_of({.start_angle_rad = 0.2, .stop_angle_rad = 0.3}).find("start_angle_rad"), std::string::npos);
  EXPECT_NE(field_of({.stop_angle_rad = -0.1}).find("stop_angle_rad"), std::string::npos);
  EXPECT_NE(field_of({.turn_rate = 0.0}).find("turn_rate"), std::string::npos);
  EXPECT_NE(field_of({.margin_m = std::numeric_limits<double>::quiet_NaN()}).find("margin_m"), std::string::npos);
  EXPECT_NE(field_of({.horizon_s = -1.0}).find("horizon_s"), std::string::npos);
  EXPECT_EQ(field_of({}), "accepted");
  EXPECT_THROW(RotationShimAgent(nullptr, {}, kContext), std::invalid_argument);
  EXPECT_THROW(RotationShimAgent(std::make_unique<ConstantAgent>(Twist{}), {.turn_rate = -1.0}, kContext),
               std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/agents/safety_shield.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "hrlnav/core/random.hpp"
#include "hrlnav/eval/episode.hpp"
#include "support/box_scans.hpp"
#include "support/test_worlds.hpp"

namespace hrlnav {
namespace {

const RobotConfig kRobot{};
const LidarConfig kLidar{};

using testing::scan_inside;

double rollout_clearance(const std::vector<float>& scan, Twist cmd, double horizon) {
  FootprintRollout rollout(kRobot, kLidar);
  rollout.set_scan(scan, 25.0);
  return rollout.clearance(cmd, horizon, kRobot.dt, kRobot.collision);
}

TEST(SafetyShield, LetsASafeCommandThroughUnchanged) {
  SafetyShield shield({}, kRobot, kLidar);
  const std::vector<float> open(static_cast<std::size_t>(kLidar.rays), static_cast<float>(kLidar.max_range));
  const Twist out = shield.filter(open, {0.5, -0.3});
  EXPECT_EQ(out.v, 0.5);
  EXPECT_EQ(out.w, -0.3);
  EXPECT_FALSE(shield.intervened());
}

TEST(SafetyShield, SlowsDownBeforeAWallAndKeepsItsMargin) {
  // A wall 1.0 m ahead (0.4 m beyond the collision footprint's front), the others far.
  const std::vector<float> scan = scan_inside({-10.0, 1.0, -10.0, 10.0});
  const SafetyShieldConfig config;
  ASSERT_LT(rollout_clearance(scan, {0.5, 0.0}, config.horizon_s), config.margin_m)
      << "full speed would come too close";
  SafetyShield shield(config, kRobot, kLidar);
  const Twist out = shield.filter(scan, {0.5, 0.0});
  EXPECT_TRUE(shield.intervened());
  EXPECT_GT(out.v, 0.0) << "a slower command is safe, so it does not stop";
  EXPECT_LT(out.v, 0.5);
  EXPECT_GE(rollout_clearance(scan, out, config.horizon_s), config.margin_m);
}

TEST(SafetyShield, StopsWhenEveryMotionGetsCloser) {
  // Walls 5 cm around the collision footprint: any motion brings a corner closer.
  const std::vector<float> scan = scan_inside(grown(kRobot.collision, 0.05));
  SafetyShield shield({}, kRobot, kLidar);
  const Twist out = shield.filter(scan, {0.5, 0.4});
  EXPECT_TRUE(shield.intervened());
  EXPECT_EQ(out.v, 0.0);
  EXPECT_EQ(out.w, 0.0);
}

TEST(SafetyShield, InsideTheMarginItMayGoOnWithoutGettingCloser) {
  // A wall 5 cm beside the footprint's left side (inside the 20 cm margin), as in a
  // narrow door: straight on keeps that distance and passes; turning into it does not.
  const std::vector<float> scan = scan_inside({-10.0, 10.0, -10.0, kRobot.collision.y_max + 0.05});
  SafetyShield shield({}, kRobot, kLidar);
  const Twist straight = shield.filter(scan, {0.4, 0.0});
  EXPECT_FALSE(shield.intervened());
  EXPECT_EQ(straight.v, 0.4);
  const Twist turned = shield.filter(scan, {0.4, 0.6});
  EXPECT_TRUE(shield.intervened());
  EXPECT_LT(turned.w, 0.6);
  EXPECT_GT(rollout_clearance(scan, turned, 1.0), 0.0);
}

TEST(SafetyShield, OnANoisySensorItKeepsAWiderMargin) {
  // The robot in a 3 m x 2.4 m box of walls, its scan once with 0.06 m of noise.
  std::vector<float> noisy = scan_inside({-1.5, 1.5, -1.2, 1.2});
  Rng rng(11);
  Lidar(kLidar).add_noise(noisy, 0.06, rng);
  SafetyShieldConfig config;
  config.margin_m = 0.1;
  SafetyShield plain(config, kRobot, kLidar);
  plain.filter(noisy, {0.5, 0.0});
  EXPECT_EQ(plain.margin(), 0.1) << "off by default";

  config.noise_margin_factor = 3.0;
  SafetyShield aware(config, kRobot, kLidar);
  EXPECT_EQ(aware.margin(), 0.1) << "no scan seen yet";
  aware.filter(noisy, {0.5, 0.0});
  EXPECT_NEAR(aware.margin(), 3.0 * 0.06, 0.04);
  aware.reset();
  aware.filter(scan_inside({-1.5, 1.5, -1.2, 1.2}), {0.5, 0.0});
  EXPECT_EQ(aware.margin(), 0.1) << "a clean scan: margin_m";
  // The command it lets through keeps the wider margin.
  aware.reset();
  const Twist out = aware.filter(noisy, {0.5, 0.0});
  FootprintRollout rollout(kRobot, kLidar);
  rollout.set_scan(noisy, 25.0);
  EXPECT_GE(rollout.clearance(out, 1.0, kRobot.dt, kRobot.collision), aware.margin() - 1e-9);
}

TEST(SafetyShield, RefusesAMalformedConfigNamingTheField) {
  auto message = [](SafetyShieldConfig c) {
    try {
      validate(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({.horizon_s = 0.0}).find("horizon_s"), std::string::npos);
  EXPECT_NE(message({.horizon_s = std::nan("")}).find("horizon_s"), std::string::npos);
  EXPECT_NE(message({.margin_m = -0.1}).find("margin_m"), std::string::npos);
  EXPECT_NE(message({.scan_range_m = 0.0}).find("scan_range_m"), std::string::npos);
  EXPECT_NE(message({.v_samples = 1}).find("v_samples"), std::string::npos);
  EXPECT_NE(message({.w_samples = 4}).find("w_samples"), std::string::npos);
  EXPECT_NE(message({.noise_margin_factor = -1.0}).find("noise_margin_factor"), std::string::npos);
  EXPECT_EQ(message({}), "accepted");
  EXPECT_THROW(SafetyShield({.margin_m = -1.0}, kRobot, kLidar), std::invalid_argument);
}

/// The 20 m room with a wall across it (x 10-10.5 m, y 6-14 m) between start and goal.
NavEnvConfig room_with_wall() {
  OccupancyGrid g = testing::walled_room(400, 400);
  g.fill_rect({200, 120}, {210, 280}, OccupancyGrid::kOccupied);
  return testing::fixed_episode(std::move(g), {6, 10, 0.0}, {15, 10}, 200);
}

TEST(ShieldedAgent, KeepsAnAgentThatDrivesAtAWallFromHittingIt) {
  NavEnv bare_env(room_with_wall());
  StraightAgent straight{bare_env.config().robot};
  ASSERT_EQ(run_episode(bare_env, straight, 1).outcome, Outcome::kCollision);

  NavEnv env(room_with_wall());
  const AgentContext context{env.config().robot, env.config().lidar};
  ShieldedAgent shielded(std::make_unique<StraightAgent>(env.config().robot), {}, context);
  EXPECT_EQ(shielded.spec(), "straight");
  const EpisodeResult r = run_episode(env, shielded, 1);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.count("shield_interventions"), 0);
  EXPECT_EQ(r.count("shield_interventions"), shielded.interventions());
  EXPECT_GT(env.pose().x, 8.0) << "it drove up to the wall before stopping";

  // A clone starts its own count; reset() clears it.
  const std::unique_ptr<Agent> copy = shielded.clone();
  shielded.reset(2);
  EXPECT_EQ(shielded.interventions(), 0);
  EXPECT_EQ(dynamic_cast<const ShieldedAgent&>(*copy).interventions(), r.count("shield_interventions"));
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/ros_bridge/controller_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "hrlnav/ros_bridge/explain.hpp"
#include "hrlnav/ros_bridge/sim_core.hpp"

namespace hrlnav::ros_bridge {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

LaserScanData full_scan(int n, float value, double stamp = 0.0) {
  LaserScanData s;
  s.stamp = stamp;
  s.angle_min = static_cast<float>(-std::numbers::pi);
  s.angle_increment = static_cast<float>(2 * std::numbers::pi / n);
  s.range_min = 0.05F;
  s.range_max = 30.0F;
  s.ranges.assign(static_cast<std::size_t>(n), value);
  return s;
}

TEST(ResampleScan, SameGeometryIsTheIdentity) {
  LaserScanData s = full_scan(512, 3.0F);
  for (std::size_t i = 0; i < 512; ++i) s.ranges[i] = 1.0F + 0.01F * static_cast<float>(i);
  const auto out = resample_scan(s, 512, 25.0);
  for (std::size_t i = 0; i < 512; ++i) ASSERT_FLOAT_EQ(out[i], s.ranges[i]);
}

TEST(ResampleScan, OtherRayCountsAndPartialFieldsOfView) {
  // 270 degrees, 1081 rays (a typical SICK/Hokuyo), front at angle 0.
  LaserScanData s;
  s.angle_min = static_cast<float>(-0.75 * std::numbers::pi);
  s.angle_increment = static_cast<float>(1.5 * std::numbers::pi / 1080);
  s.range_min = 0.1F;
  s.range_max = 20.0F;
  s.ranges.assign(1081, 4.0F);
  s.ranges[540] = 1.5F;  // straight ahead
  const auto out = resample_scan(s, 512, 25.0);
  EXPECT_FLOAT_EQ(out[256], 1.5F);  // target ray 256 points forward
  EXPECT_FLOAT_EQ(out[128], 4.0F);  // -90 degrees: covered
  EXPECT_FLOAT_EQ(out[0], 25.0F);   // straight back: not covered, no return
  EXPECT_FLOAT_EQ(out[20], 25.0F);
}

TEST(ResampleScan, InvalidReturnsBecomeNoReturn) {
  LaserScanData s = full_scan(360, 2.0F);
  s.ranges[180] = std::nanf("");   // front (angle 0)
  s.ranges[90] = kInf;
  s.ranges[270] = 0.01F;           // below range_min
  s.ranges[0] = 35.0F;             // above range_max
  const auto out = resample_scan(s, 512, 25.0);
  EXPECT_FLOAT_EQ(out[256], 25.0F);
  EXPECT_FLOAT_EQ(out[128], 25.0F);
  EXPECT_FLOAT_EQ(out[384], 25.0F);
  EXPECT_FLOAT_EQ(out[0], 25.0F);
  EXPECT_FLOAT_EQ(out[300], 2.0F);
  for (const float r : out) ASSERT_TRUE(std::isfinite(r));
}

TEST(ResampleScan, ReversedAndDegenerateScans) {
  LaserScanData s = full_scan(360, 2.0F);
  s.angle_min = static_cast<float>(std::numbers::pi);
  s.angle_increment = -s.angle_increment;  // clockwise
  s.ranges[90] = 1.0F;                     // pi - pi/2 = +pi/2: left
  const auto out = resample_scan(s, 512, 25.0);
  EXPECT_FLOAT_EQ(out[384], 1.0F);
  LaserScanData empty;
  EXPECT_EQ(resample_scan(empty, 512, 25.0), std::vector<float>(512, 25.0F));
  LaserScanData zero_inc = full_scan(10, 1.0F);
  zero_inc.angle_increment = 0.0F;
  EXPECT_EQ(resample_scan(zero_inc, 8, 6.0), std::vector<float>(8, 6.0F));
}

class ControllerTest : public ::testing::Test {
 protected:
  ControllerCore controller{ControllerSettings{"dwa", 0.5, 0.5}};
  void feed(double t, double x = 0.0) {
    controller.on_scan(full_scan(512, 10.0F, t));
    controller.on_odom(OdomData{t, x, 0.0, 0.0, 0.0, 0.0});
  }
};

TEST_F(ControllerTest, StopsWithoutGoalScanOrFreshData) {
  EXPECT_EQ(controller.update(0.0).reason, "no goal");
  controller.set_goal(5.0, 0.0);
  EXPECT_EQ(controller.update(0.0).reason, "no scan");
  feed(1.0);
  const ControlOutput ok = controller.update(1.1);
  EXPECT_TRUE(ok.driving);
  EXPECT_GT(ok.v, 0.0);
  const ControlOutput stale = controller.update(1.6);
  EXPECT_FALSE(stale.driving);
  EXPECT_EQ(stale.reason, "stale scan");
  EXPECT_EQ(stale.v, 0.0);
  EXPECT_EQ(stale.w, 0.0);
  controller.on_scan(full_scan(512, 10.0F, 1.6));
  EXPECT_EQ(controller.update(1.65).reason, "stale odometry");
}

TEST_F(ControllerTest, StopsAtTheGoalAndIgnoresBrokenGoals) {
  controller.set_goal(5.0, 0.0);
  feed(0.0, 4.8);
  EXPECT_EQ(controller.update(0.1).reason, "goal reached");
  controller.set_goal(std::nan(""), 1.0);  // ignored
  EXPECT_EQ(controller.update(0.1).reason, "goal reached");
  controller.set_goal(9.0, 0.0);
  EXPECT_TRUE(controller.update(0.1).driving);
}

TEST_F(ControllerTest, NeverNanAlwaysWithinLimits) {
  controller.set_goal(3.0, 2.0);
  for (int i = 0; i < 50; ++i) {
    LaserScanData s = full_scan(720, 1.5F, i * 0.2);
    for (std::size_t k = 0; k < s.ranges.size(); k += 7) s.ranges[k] = std::nanf("");
    for (std::size_t k = 3; k < s.ranges.size(); k += 11) s.ranges[k] = kInf;
    controller.on_scan(s);
    controller.on_odom(OdomData{i * 0.2, 0.0, 0.0, 0.3, 0.0, 0.0});
    const ControlOutput c = controller.update(i * 0.2 + 0.05);
    ASSERT_TRUE(std::isfinite(c.v) && std::isfinite(c.w));
    ASSERT_GE(c.v, 0.0);
    ASSERT_LE(c.v, 0.5);
    ASSERT_LE(std::abs(c.w), 0.64);
  }
}

TEST(ControllerCore, BadSettingsAreRejected) {
  EXPECT_THROW(ControllerCore(ControllerSettings{"warp", 0.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(ControllerCore(ControllerSettings{"dwa", 0.0, 0.5}), std::invalid_argument);
}

TEST(SimCore, DrivesTheScenarioAndExposesWhatARobotPublishes) {
  SimCore sim(SimSettings{"corridor", 1, false});
  double x = 0;
  double y = 0;
  double yaw = 0;
  sim.pose(x, y, yaw);
  EXPECT_NEAR(x, 2.5, 1e-9);
  EXPECT_EQ(sim.scan().size(), 512U);
  EXPECT_EQ(sim.pedestrians().size(), 4U);
  const MapData m = sim.map();
  EXPECT_EQ(m.width, 680);
  EXPECT_EQ(m.cells.size(), static_cast<std::size_t>(680 * 300));
  for (int i = 0; i < 10; ++i) sim.step(0.5, 0.0);
  sim.pose(x, y, yaw);
  EXPECT_NEAR(x, 3.5, 1e-6);
  EXPECT_NEAR(sim.time(), 2.0, 1e-12);
  sim.step(std::nan(""), 1.0);  // treated as a stop
  double v = 1;
  double w = 1;
  sim.velocity(v, w);
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(sim.status(), "running");
  EXPECT_EQ(sim.footprint().size(), 4U);
  EXPECT_DOUBLE_EQ(sim.footprint("collision")[2].first, 0.6);   // front of the collision box
  EXPECT_DOUBLE_EQ(sim.footprint("discomfort")[2].second, 1.1);
}

}  // namespace
}  // namespace hrlnav::ros_bridge

namespace hrlnav::ros_bridge {
namespace {

TEST(ExplainRecording, ReplaysEveryScanWithTheLatestOdometry) {
  Recording rec;
  for (int i = 0; i < 20; ++i) {
    rec.odometry.push_back({0.1 * i, 0.05 * i, 0.0, 0.0, 0.25, 0.0});
    rec.scans.push_back(full_scan(360, 8.0F, 0.1 * i + 0.01));
  }
  rec.goal = std::make_pair(6.0, 0.0);
  const ExplanationTrace t = explain_recording(rec, "straight", std::nullopt);
  ASSERT_EQ(t.time_s.size(), 20U);
  EXPECT_NEAR(t.time_s.back(), 1.9, 1e-9);
  EXPECT_EQ(t.reason.front(), "driving");
  EXPECT_DOUBLE_EQ(t.v.front(), 0.5);  // straight at a goal dead ahead
  EXPECT_TRUE(t.names.empty());        // straight does not explain itself
  // A given goal wins over the recorded one: behind the robot, so it turns first.
  const ExplanationTrace back = explain_recording(rec, "straight", std::make_pair(-5.0, 0.0));
  EXPECT_DOUBLE_EQ(back.v.front(), 0.0);
}

TEST(ExplainRecording, MissingPiecesAreClearErrors) {
  Recording rec;
  EXPECT_THROW(explain_recording(rec, "dwa", std::nullopt), std::invalid_argument);  // no goal
  EXPECT_THROW(explain_recording(rec, "dwa", std::make_pair(1.0, 1.0)), std::invalid_argument);  // no scans
  rec.scans.push_back(full_scan(10, 1.0F));
  EXPECT_THROW(explain_recording(rec, "dwa", std::make_pair(1.0, 1.0)), std::invalid_argument);  // no odometry
  rec.odometry.push_back({});
  EXPECT_THROW(explain_recording(rec, "warp", std::make_pair(1.0, 1.0)), std::invalid_argument);  // unknown agent
}

}  // namespace
}  // namespace hrlnav::ros_bridge

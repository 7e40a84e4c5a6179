#include "hrlnav/ros_bridge/controller_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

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
  s.ranges[180] = std::nanf("");  // front (angle 0)
  s.ranges[90] = kInf;
  s.ranges[270] = 0.01F;  // below range_min
  s.ranges[0] = 35.0F;    // above range_max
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

TEST(Controller, TheShieldSlowsAStraightAgentBeforeAnObstacleAhead) {
  // Something 1.0 m straight ahead (rays within 0.5 rad of the heading), the rest far;
  // the goal lies beyond it. "straight" alone drives at it at full speed.
  LaserScanData scan = full_scan(512, 10.0F, 0.0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    if (std::abs(a) < 0.5) scan.ranges[i] = static_cast<float>(1.0 / std::cos(a));
  }
  ControllerSettings settings{"straight", 0.5, 0.5};
  ControllerCore bare(settings);
  settings.deploy_settings = {"shield=on"};
  ControllerCore shielded(settings);
  for (ControllerCore* c : {&bare, &shielded}) {
    c->set_goal(5.0, 0.0);
    c->on_scan(scan);
    c->on_odom(OdomData{0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  }
  const ControlOutput fast = bare.update(0.1);
  EXPECT_EQ(fast.v, 0.5);
  EXPECT_FALSE(fast.shield_intervened);
  const ControlOutput slow = shielded.update(0.1);
  EXPECT_TRUE(slow.driving);
  EXPECT_TRUE(slow.shield_intervened);
  EXPECT_LT(slow.v, 0.5);
  settings.deploy_settings = {"shield.margin_m=-0.1"};
  EXPECT_THROW(ControllerCore{settings}, InputError);
  settings.deploy_settings = {"shield.margin_m=0.1", "shield.noise_margin_factor=-1"};
  EXPECT_THROW(ControllerCore{settings}, InputError);
}

TEST(Controller, TheRotationShimTurnsInPlaceTowardsAGoalBehind) {
  // Open all round, the goal 5 m behind the robot: "straight" would drive off in an
  // arc; behind the shim the robot turns on the spot first, and says so.
  ControllerSettings settings{"dwa", 0.5, 0.5};
  settings.deploy_settings = {"rotation_shim=on", "shield=on"};
  ControllerCore shimmed(settings);
  shimmed.set_goal(-5.0, 0.0);
  shimmed.on_scan(full_scan(512, 10.0F, 0.0));
  shimmed.on_odom(OdomData{0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  const ControlOutput c = shimmed.update(0.1);
  EXPECT_TRUE(c.driving);
  EXPECT_TRUE(c.shim_turning);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_GT(std::abs(c.w), 0.1);
  settings.deploy_settings = {"rotation_shim.start_angle_rad=-1"};
  EXPECT_THROW(ControllerCore{settings}, InputError);
}

TEST(Controller, TheBackUpRecoveryBacksUpAfterStandingStill) {
  // An agent that stands ("idle"), open all round: after 2 s of updates at the
  // policy's 5 Hz the recovery sends a negative speed on cmd_vel, and says so.
  // Nothing moves round it, so waiting for people (4 s) changes nothing.
  ControllerSettings settings{"idle", 0.5, 0.5};
  for (const double people_wait_s : {0.0, 4.0}) {
    settings.deploy_settings = {"back_up.people_wait_s=" + std::to_string(people_wait_s)};
    ControllerCore core(settings);
    core.set_goal(5.0, 0.0);
    ControlOutput c;
    int first_back = -1;
    for (int i = 0; i < 15 && first_back < 0; ++i) {
      core.on_scan(full_scan(512, 10.0F, i * 0.2));
      core.on_odom(OdomData{i * 0.2, 0.0, 0.0, 0.0, 0.0, 0.0});
      c = core.update(i * 0.2 + 0.05);
      ASSERT_TRUE(c.driving) << c.reason;
      if (c.backing_up) first_back = i;
    }
    EXPECT_EQ(first_back, 9) << "the tenth update completes the 2 s window (people wait " << people_wait_s << " s)";
    EXPECT_DOUBLE_EQ(c.v, -0.2);
  }
  settings.deploy_settings = {"back_up.speed=-0.1"};
  EXPECT_THROW(ControllerCore{settings}, InputError);
  settings.deploy_settings = {"back_up.people_wait_s=1"};  // shorter than the 2 s it always waits
  try {
    ControllerCore core(settings);
    FAIL() << "a people wait shorter than back_up_after was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("people_wait_s"), std::string::npos) << e.what();
  }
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

/// A 20 m x 10 m map (0.1 m cells, origin (-5, -5)) walled all round, with a wall
/// across the middle from the left to 15 m: the way from the lower half to the
/// upper half is round its right end. Unknown cells (-1) seal the right edge.
MapData u_turn_map() {
  MapData m{200, 100, 0.1, -5.0, -5.0, {}};
  m.cells.assign(200 * 100, 0);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 200; ++x) {
      const bool border = x == 0 || y == 0 || y == 99;
      const bool wall = y >= 48 && y <= 52 && x < 150;
      if (border || wall) m.cells[static_cast<std::size_t>(y * 200 + x)] = 100;
      if (x == 199) m.cells[static_cast<std::size_t>(y * 200 + x)] = -1;
    }
  }
  return m;
}

ControllerSettings guided(const std::string& agent) {
  ControllerSettings s{agent, 0.5, 0.5};
  s.deploy_settings = {"route=on"};
  return s;
}

TEST(ControllerRouteGuide, WaitsForTheMapAndItsPose) {
  ControllerCore c(guided("straight"));
  c.set_map_goal(-3.0, 2.5);
  c.on_scan(full_scan(512, 10.0F, 0.0));
  c.on_odom(OdomData{0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(c.update(0.1).reason, "no map");
  c.set_map(u_turn_map());
  EXPECT_EQ(c.update(0.1).reason, "no map pose");
  c.set_map_to_odom(-3.0, -2.5, 0.0);
  EXPECT_TRUE(c.update(0.1).driving);
  c.clear_map_to_odom();
  EXPECT_EQ(c.update(0.1).reason, "no map pose");
}

TEST(ControllerRouteGuide, DrivesRoundTheWallInTheOdometryFrame) {
  // The odometry frame starts at map (-3, -2.5), turned by 90 degrees: the robot
  // stands there facing map +x (odom yaw -90 degrees). The goal, on the map, lies
  // 5 m straight across the wall.
  ControllerCore c(guided("straight"));
  c.set_map(u_turn_map());
  const Pose2 map_to_odom{-3.0, -2.5, std::numbers::pi / 2};
  c.set_map_to_odom(map_to_odom.x, map_to_odom.y, map_to_odom.theta);
  const Vec2 goal_on_map{-3.0, 2.5};
  c.set_map_goal(goal_on_map.x, goal_on_map.y);
  Pose2 odom{0.0, 0.0, -std::numbers::pi / 2};
  const OccupancyGrid walls = [] {
    const MapData m = u_turn_map();
    OccupancyGrid g(GridGeometry{m.width, m.height, m.resolution, {m.origin_x, m.origin_y}});
    for (std::size_t i = 0; i < m.cells.size(); ++i)
      g.cells()[i] = m.cells[i] != 0 ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
    return g;
  }();
  double t = 0.0;
  ControlOutput out;
  bool first = true;
  double max_x_on_map = -10.0;
  for (int step = 0; step < 800; ++step, t += 0.2) {
    c.on_scan(full_scan(512, 10.0F, t));
    c.on_odom(OdomData{t, odom.x, odom.y, odom.theta, 0.0, 0.0});
    out = c.update(t + 0.01);
    if (out.reason == "goal reached") break;
    ASSERT_TRUE(out.driving) << out.reason;
    ASSERT_TRUE(out.has_waypoint);
    if (first) {
      // The first update planned the route, from the robot to the goal.
      ASSERT_TRUE(out.route_changed);
      ASSERT_GT(out.route.size(), 10U);
      EXPECT_NEAR(out.route.back().first, goal_on_map.x, 1e-9);
      EXPECT_NEAR(out.route.back().second, goal_on_map.y, 1e-9);
      EXPECT_GT(out.waypoint_x, -3.0 + 2.0);  // along the lower half, away from the goal
      first = false;
    }
    // Unicycle kinematics in the odometry frame.
    odom.theta = wrap_angle(odom.theta + out.w * 0.2);
    odom.x += out.v * 0.2 * std::cos(odom.theta);
    odom.y += out.v * 0.2 * std::sin(odom.theta);
    const Vec2 on_map = map_to_odom.transform(odom.position());
    max_x_on_map = std::max(max_x_on_map, on_map.x);
    ASSERT_FALSE(walls.is_obstacle(on_map)) << "step " << step << " at " << on_map.x << ", " << on_map.y;
  }
  EXPECT_EQ(out.reason, "goal reached");
  EXPECT_GT(max_x_on_map, 10.0);  // it went round the wall's end (x = 10 m on the map)
  // Without the route the straight agent drives at the goal, into the wall.
  ControllerCore bare(ControllerSettings{"straight", 0.5, 0.5});
  bare.set_goal(map_to_odom.inverse_transform(goal_on_map).x, map_to_odom.inverse_transform(goal_on_map).y);
  bare.on_scan(full_scan(512, 10.0F, 0.0));
  bare.on_odom(OdomData{0.0, 0.0, 0.0, -std::numbers::pi / 2, 0.0, 0.0});
  EXPECT_FALSE(bare.update(0.01).has_waypoint);
}

TEST(ControllerRouteGuide, StopsWhenNoRouteLeadsToTheGoal) {
  MapData m = u_turn_map();
  for (int y = 48; y <= 52; ++y) {
    for (int x = 150; x < 200; ++x) m.cells[static_cast<std::size_t>(y * 200 + x)] = 100;  // the way round is closed
  }
  ControllerCore c(guided("straight"));
  c.set_map(m);
  c.set_map_to_odom(0.0, 0.0, 0.0);
  c.set_map_goal(-3.0, 2.5);
  c.on_scan(full_scan(512, 10.0F, 0.0));
  c.on_odom(OdomData{0.0, -3.0, -2.5, 0.0, 0.0, 0.0});
  const ControlOutput out = c.update(0.1);
  EXPECT_FALSE(out.driving);
  EXPECT_EQ(out.reason, "no route to goal");
  EXPECT_EQ(out.v, 0.0);
  // A new map that opens the way again: it plans and drives.
  c.set_map(u_turn_map());
  EXPECT_TRUE(c.update(0.1).driving);
}

TEST(ControllerRouteGuide, MalformedMapsAreClearErrors) {
  ControllerCore c(guided("dwa"));
  MapData m = u_turn_map();
  m.cells.pop_back();
  try {
    c.set_map(m);
    FAIL() << "a map with a missing cell was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cells"), std::string::npos) << e.what();
  }
  m = u_turn_map();
  m.resolution = 0.0;
  EXPECT_THROW(c.set_map(m), std::invalid_argument);
  m = u_turn_map();
  m.width = -1;
  EXPECT_THROW(c.set_map(m), std::invalid_argument);
  ControllerSettings bad = guided("dwa");
  bad.deploy_settings = {"route.lookahead_m=0"};
  EXPECT_THROW(ControllerCore{bad}, InputError);
  bad = guided("dwa");
  bad.occupied_threshold = 0;
  EXPECT_THROW(ControllerCore{bad}, std::invalid_argument);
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
  EXPECT_DOUBLE_EQ(sim.footprint("collision")[2].first, 0.6);  // front of the collision box
  EXPECT_DOUBLE_EQ(sim.footprint("discomfort")[2].second, 1.1);
  // The paper's base never reverses; one that may (a controller's back-up) does.
  sim.step(-0.2, 0.0);
  sim.pose(x, y, yaw);
  EXPECT_NEAR(x, 3.5, 1e-6);
  SimCore reversing(SimSettings{"corridor", 1, false, 0.2});
  for (int i = 0; i < 5; ++i) reversing.step(-0.2, 0.0);
  reversing.pose(x, y, yaw);
  EXPECT_NEAR(x, 2.3, 1e-6);
  EXPECT_THROW(SimCore(SimSettings{"corridor", 1, false, -1.0}), std::invalid_argument);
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
  EXPECT_THROW(explain_recording(rec, "dwa", std::nullopt), std::invalid_argument);              // no goal
  EXPECT_THROW(explain_recording(rec, "dwa", std::make_pair(1.0, 1.0)), std::invalid_argument);  // no scans
  rec.scans.push_back(full_scan(10, 1.0F));
  EXPECT_THROW(explain_recording(rec, "dwa", std::make_pair(1.0, 1.0)), std::invalid_argument);  // no odometry
  rec.odometry.push_back({});
  EXPECT_THROW(explain_recording(rec, "warp", std::make_pair(1.0, 1.0)), std::invalid_argument);  // unknown agent
}

}  // namespace
}  // namespace hrlnav::ros_bridge

#include "hrlnav/sim/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace hrlnav {
namespace {

TEST(Robot, StraightLineAdvancesVdt) {
  const RobotConfig rc;
  const Pose2 p = integrate({1.0, 2.0, std::numbers::pi / 2}, {0.5, 0.0}, rc);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.1, 1e-12);
  EXPECT_NEAR(p.theta, std::numbers::pi / 2, 1e-12);
}

TEST(Robot, RotatesAboutTheOffsetCentre) {
  const RobotConfig rc;
  Pose2 p{0.0, 0.0, 0.0};
  const Vec2 centre{rc.rotation_center_offset, 0.0};
  for (int i = 0; i < 10; ++i) {
    p = integrate(p, {0.0, 0.64}, rc);
    // Rotation in place keeps the centre of rotation fixed.
    const Vec2 c = p.transform({rc.rotation_center_offset, 0.0});
    EXPECT_NEAR(c.x, centre.x, 1e-12);
    EXPECT_NEAR(c.y, centre.y, 1e-12);
  }
  EXPECT_NEAR(p.theta, wrap_angle(10 * 0.64 * 0.2), 1e-12);
}

TEST(Robot, ArcMatchesTheReferenceFormula) {
  const RobotConfig rc;
  const Pose2 start{3.0, -1.0, 2.5};
  const Twist cmd{0.4, -0.3};
  const Pose2 p = integrate(start, cmd, rc);
  const double d = rc.rotation_center_offset;
  const double th = wrap_angle(start.theta + cmd.w * rc.dt);
  EXPECT_NEAR(p.x, start.x + d * std::cos(start.theta) + cmd.v * rc.dt * std::cos(th) - d * std::cos(th), 1e-12);
  EXPECT_NEAR(p.y, start.y + d * std::sin(start.theta) + cmd.v * rc.dt * std::sin(th) - d * std::sin(th), 1e-12);
  EXPECT_NEAR(p.theta, th, 1e-12);
}

TEST(Robot, HeadingWraps) {
  const RobotConfig rc;
  const Pose2 p = integrate({0, 0, std::numbers::pi - 0.01}, {0.0, 0.64}, rc);
  EXPECT_LT(p.theta, 0.0);
  EXPECT_GE(p.theta, -std::numbers::pi);
}

TEST(Robot, ClipsOutOfRangeAndRejectsNonFinite) {
  const RobotConfig rc;
  const auto ok = clip_twist({0.3, -0.2}, rc);
  EXPECT_FALSE(ok.clipped);
  EXPECT_EQ(ok.twist, (Twist{0.3, -0.2}));
  const auto clipped = clip_twist({0.9, -2.0}, rc);
  EXPECT_TRUE(clipped.clipped);
  EXPECT_EQ(clipped.twist, (Twist{0.5, -0.64}));
  EXPECT_TRUE(clip_twist({-0.1, 0.0}, rc).clipped);
  EXPECT_THROW(clip_twist({std::nan(""), 0.0}, rc), std::invalid_argument);
  EXPECT_THROW(clip_twist({0.0, std::numeric_limits<double>::infinity()}, rc), std::invalid_argument);
}

TEST(Robot, BacksUpOnlyWhereTheBaseAllowsIt) {
  RobotConfig rc;
  EXPECT_EQ(clip_twist({-0.1, 0.0}, rc).twist.v, 0.0) << "the paper's robot never reverses";
  rc.reverse_max = 0.2;
  EXPECT_EQ(lowest_speed(rc), -0.2);
  EXPECT_FALSE(clip_twist({-0.1, 0.0}, rc).clipped);
  EXPECT_EQ(clip_twist({-0.5, 0.0}, rc).twist.v, -0.2);
  // Backing up straight from the origin, heading +x: the base moves to -x.
  rc.dt = 1.0;
  const Pose2 p = integrate({}, {-0.2, 0.0}, rc);
  EXPECT_NEAR(p.x, -0.2, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/sensor/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace hrlnav {
namespace {

std::shared_ptr<const OccupancyGrid> room() {
  OccupancyGrid g(GridGeometry{200, 200, 0.05, {0, 0}});  // 10 m square, 1-cell walls
  g.fill_rect({0, 0}, {199, 0}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 199}, {199, 199}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 0}, {0, 199}, OccupancyGrid::kOccupied);
  g.fill_rect({199, 0}, {199, 199}, OccupancyGrid::kOccupied);
  return std::make_shared<const OccupancyGrid>(std::move(g));
}

TEST(Lidar, DefaultIsThePapersSensor) {
  const Lidar lidar;
  EXPECT_EQ(lidar.rays(), 512);
  EXPECT_DOUBLE_EQ(lidar.angle(0), -std::numbers::pi);
  EXPECT_NEAR(lidar.increment(), 2 * std::numbers::pi / 512, 1e-15);
  EXPECT_DOUBLE_EQ(lidar.config().max_range, 25.0);
}

TEST(Lidar, PartialFieldOfViewIncludesBothEnds) {
  const Lidar lidar({.rays = 181, .fov = std::numbers::pi, .first_angle = -std::numbers::pi / 2, .max_range = 6});
  EXPECT_NEAR(lidar.angle(180), std::numbers::pi / 2, 1e-12);
  EXPECT_THROW(Lidar({.rays = 0}), std::invalid_argument);
  EXPECT_THROW(Lidar({.rays = 8, .fov = 7.0}), std::invalid_argument);
}

TEST(Lidar, ScanOfASquareRoom) {
  const auto map = room();
  const GridRayCaster caster(map);
  const Lidar lidar;
  std::vector<float> scan(512);
  lidar.scan(caster, {5.0, 5.0, 0.0}, {}, scan);
  EXPECT_NEAR(scan[256], 4.95, 1e-5);  // ray 256 points forward (+x): wall cell starts at 9.95
  EXPECT_NEAR(scan[0], 4.95, 1e-5);    // backwards: wall cell ends at 0.05
  EXPECT_NEAR(scan[384], 4.95, 1e-5);  // left (+y)
  // Turning the robot turns the scan.
  std::vector<float> turned(512);
  lidar.scan(caster, {5.0, 3.0, std::numbers::pi / 2}, {}, turned);
  EXPECT_NEAR(turned[256], 6.95, 1e-5);  // now facing +y
}

TEST(Lidar, SeesCirclesAndBoxesExactly) {
  const auto map = room();
  const GridRayCaster caster(map);
  const Lidar lidar;
  const Circle legs[] = {{{6.0, 5.0}, 0.1}, {{5.0, 2.0}, 0.2}};
  const OrientedBox bodies[] = {{{3.0, 7.0, 0.3}, {-0.19, 0.19, -0.22, 0.22}}};
  const Pose2 pose{5.0, 5.0, 0.4};
  std::vector<float> scan(512);
  lidar.scan(caster, pose, {legs, bodies}, scan);
  std::vector<float> walls(512);
  lidar.scan(caster, pose, {}, walls);
  int changed = 0;
  for (int i = 0; i < 512; ++i) {
    const double a = pose.theta + lidar.angle(i);
    const Vec2 d{std::cos(a), std::sin(a)};
    double expected = walls[static_cast<std::size_t>(i)];
    for (const Circle& c : legs) expected = std::min(expected, ray_intersect(pose.position(), d, c));
    for (const OrientedBox& b : bodies) expected = std::min(expected, ray_intersect(pose.position(), d, b));
    ASSERT_NEAR(scan[static_cast<std::size_t>(i)], expected, 1e-5) << "ray " << i;
    changed += scan[static_cast<std::size_t>(i)] < walls[static_cast<std::size_t>(i)] ? 1 : 0;
  }
  EXPECT_GT(changed, 10);
}

TEST(Lidar, ThresholdScanTracesTheFootprint) {
  const Lidar lidar;
  const Rect collision{-0.70, 0.60, -0.60, 0.60};
  const auto thr = lidar.threshold_scan(collision);
  EXPECT_NEAR(thr[256], 0.60, 1e-6);  // forward
  EXPECT_NEAR(thr[0], 0.70, 1e-6);    // backward
  EXPECT_NEAR(thr[384], 0.60, 1e-6);  // left
  for (int i = 0; i < 512; ++i) {
    const double a = lidar.angle(i);
    const Vec2 p{thr[static_cast<std::size_t>(i)] * std::cos(a), thr[static_cast<std::size_t>(i)] * std::sin(a)};
    const bool on_x_edge = std::abs(p.x - 0.6) < 1e-5 || std::abs(p.x + 0.7) < 1e-5;
    const bool on_y_edge = std::abs(std::abs(p.y) - 0.6) < 1e-5;
    ASSERT_TRUE(on_x_edge || on_y_edge) << i;
  }
  EXPECT_THROW(lidar.threshold_scan(Rect{1, 2, 1, 2}), std::invalid_argument);
}

TEST(Lidar, NoiseOnlyOnReturnsAndClipped) {
  const Lidar lidar({.rays = 4000, .max_range = 10.0});
  std::vector<float> ranges(4000, 5.0F);
  for (std::size_t i = 0; i < ranges.size(); i += 2) ranges[i] = 10.0F;  // no return
  Rng rng(3);
  lidar.add_noise(ranges, 0.05, rng);
  double sum = 0;
  double sq = 0;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (i % 2 == 0) {
      ASSERT_EQ(ranges[i], 10.0F);
    } else {
      sum += ranges[i] - 5.0;
      sq += (ranges[i] - 5.0) * (ranges[i] - 5.0);
    }
  }
  EXPECT_NEAR(sum / 2000, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sq / 2000), 0.05, 0.005);
  std::vector<float> near(100, 0.01F);
  lidar.add_noise(near, 1.0, rng);
  for (const float r : near) ASSERT_GE(r, 0.0F);
}

}  // namespace
}  // namespace hrlnav

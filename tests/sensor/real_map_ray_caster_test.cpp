// The ray caster on the real SLAM maps in ../shared/maps (ragged walls, speckle,
// large free exteriors, odd sizes), at the scales and origins the paper uses them
// with, against the textbook traversal. Skips where ../shared is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "hrlnav/core/random.hpp"
#include "hrlnav/map/ros_map.hpp"
#include "hrlnav/sensor/grid_ray_caster.hpp"
#include "hrlnav/sensor/lidar.hpp"

#include "support/reference_ray_caster.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

const fs::path kMaps = fs::path(HRLNAV_SHARED_DIR) / "maps";

struct MapCase {
  std::string name;
  double scale;
  bool zero_origin;
};

std::vector<MapCase> all_cases() {
  std::vector<MapCase> out;
  for (const char* name : {"asl_office_j", "atc", "floor_3_0607", "house", "indoor", "keti4floor"}) {
    for (double scale : {1.0, 1.2, 1.5, 2.0}) {
      for (bool zero : {false, true}) out.push_back({name, scale, zero});
    }
  }
  return out;
}

std::string case_name(const MapCase& c) {
  return c.name + "_x" + std::to_string(static_cast<int>(std::lround(c.scale * 10))) +
         (c.zero_origin ? "_origin0" : "_fileorigin");
}

/// Compares one full scan from `pose` with the textbook traversal, ray by ray.
void expect_scan_matches(const GridRayCaster& caster, const Lidar& lidar, const Pose2& pose, const std::string& where) {
  const double max_range = lidar.config().max_range;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  std::vector<Vec2> dirs(static_cast<std::size_t>(lidar.rays()));
  for (int i = 0; i < lidar.rays(); ++i) {
    const Vec2 local = lidar.ray_point(i, 1.0);
    dirs[static_cast<std::size_t>(i)] = {c * local.x - s * local.y, s * local.x + c * local.y};
  }
  std::vector<double> ranges(dirs.size());
  caster.cast_many({pose.x, pose.y}, dirs, max_range, ranges);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const double expected = testing::textbook_cast(caster.grid(), {pose.x, pose.y}, dirs[i], max_range);
    ASSERT_NEAR(ranges[i], expected, 1e-9) << where << " ray " << i;
  }
}

class RealMapRayCaster : public ::testing::TestWithParam<MapCase> {};

TEST_P(RealMapRayCaster, FullScansMatchTheTextbookTraversal) {
  const MapCase& c = GetParam();
  const fs::path yaml = kMaps / (c.name + ".yaml");
  if (!fs::exists(yaml)) GTEST_SKIP() << yaml << " not found (the paper's maps live in ../shared)";
  MapLoadOptions options;
  options.resolution_scale = c.scale;
  if (c.zero_origin) options.origin = Vec2{0.0, 0.0};
  auto grid = std::make_shared<const OccupancyGrid>(load_ros_map(yaml, options));
  const GridRayCaster caster(grid);
  const Lidar lidar;
  const GridGeometry& g = grid->geometry();
  Rng rng(std::hash<std::string>{}(case_name(c)) & 0xffffffffU);
  const auto random_free_cell = [&] {
    CellIndex cell;
    do {
      cell = {static_cast<int>(rng.uniform_int(0, g.width - 1)), static_cast<int>(rng.uniform_int(0, g.height - 1))};
    } while (grid->is_obstacle(cell));
    return cell;
  };
  // Random free poses, a quarter of them with a heading that puts rays exactly on
  // the grid's axes (the headings that used to hang).
  constexpr double kAxis[] = {0.0, std::numbers::pi / 2, std::numbers::pi, -std::numbers::pi / 2};
  for (int q = 0; q < 40; ++q) {
    const CellIndex cell = random_free_cell();
    const Pose2 pose{g.origin.x + (cell.x + rng.uniform(0.0, 1.0)) * g.resolution,
                     g.origin.y + (cell.y + rng.uniform(0.0, 1.0)) * g.resolution,
                     q % 4 == 0 ? kAxis[q / 4 % 4] : rng.uniform(-std::numbers::pi, std::numbers::pi)};
    expect_scan_matches(caster, lidar, pose, "random pose " + std::to_string(q));
    if (HasFatalFailure()) return;
  }
  // Poses on cell corners and tile corners (even cells), axis and diagonal headings.
  for (int q = 0; q < 16; ++q) {
    CellIndex cell = random_free_cell();
    if (q % 2 == 0) cell = {cell.x & ~1, cell.y & ~1};
    const Pose2 pose{g.origin.x + cell.x * g.resolution, g.origin.y + cell.y * g.resolution,
                     (q % 8) * std::numbers::pi / 4};
    expect_scan_matches(caster, lidar, pose, "boundary pose " + std::to_string(q));
    if (HasFatalFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(SharedMaps, RealMapRayCaster, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<MapCase>& info) { return case_name(info.param); });

/// The two poses of the building map that used to hang the scan for ever.
TEST(RealMapRayCasterRegression, AslOfficePosesThatHungScanAtOnce) {
  const fs::path yaml = kMaps / "asl_office_j.yaml";
  if (!fs::exists(yaml)) GTEST_SKIP() << yaml << " not found (the paper's maps live in ../shared)";
  MapLoadOptions options;
  options.origin = Vec2{0.0, 0.0};
  auto grid = std::make_shared<const OccupancyGrid>(load_ros_map(yaml, options));
  const GridRayCaster caster(grid);
  const Lidar lidar;
  expect_scan_matches(caster, lidar, {48.13, 13.97, 0.0}, "(48.13, 13.97, 0)");
  expect_scan_matches(caster, lidar, {7.33, 14.09, 0.0}, "(7.33, 14.09, 0)");
}

}  // namespace
}  // namespace hrlnav

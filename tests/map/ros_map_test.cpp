#include "hrlnav/map/ros_map.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"

#include "support/expect_input_error.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

const fs::path kData = HRLNAV_TEST_DATA_DIR;
const fs::path kShared = HRLNAV_SHARED_DIR;

TEST(LoadRosMap, SmallMapCellsAndGeometry) {
  const OccupancyGrid g = load_ros_map(kData / "small_map.yaml");
  EXPECT_EQ(g.width(), 8);
  EXPECT_EQ(g.height(), 4);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(g.origin().x, -1.0);
  EXPECT_DOUBLE_EQ(g.origin().y, 2.0);
  // Image row 0 (top) is grid row 3; the wall column x=3 spans image rows 0..2.
  EXPECT_EQ(g.at({3, 3}), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.at({3, 1}), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.at({3, 0}), OccupancyGrid::kFree);
  // The grey (205) pixel at image (6, 2) is unknown, occupied by default.
  EXPECT_EQ(g.at({6, 1}), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.counts().occupied, 4U);
  // World lookups: cell (3, 1) spans x in [0.5, 1.0), y in [2.5, 3.0).
  EXPECT_TRUE(g.is_obstacle(Vec2{0.75, 2.75}));
  EXPECT_FALSE(g.is_obstacle(Vec2{0.75, 2.25}));
}

TEST(LoadRosMap, OptionsKeepUnknownScaleAndMoveOrigin) {
  MapLoadOptions o;
  o.unknown_is_occupied = false;
  o.resolution_scale = 2.0;
  o.origin = Vec2{0.0, 0.0};
  const OccupancyGrid g = load_ros_map(kData / "small_map.yaml", o);
  EXPECT_EQ(g.at({6, 1}), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.counts().unknown, 1U);
  EXPECT_DOUBLE_EQ(g.resolution(), 1.0);
  EXPECT_DOUBLE_EQ(g.origin().x, 0.0);
}

TEST(OccupancyFromImage, ScaleNegateAndRawModes) {
  GrayImage img;
  img.width = 3;
  img.height = 1;
  img.value = {0.0, 128.0, 255.0};
  RosMapMetadata meta;
  meta.resolution = 1.0;
  meta.mode = RosMapMetadata::Mode::kScale;
  MapLoadOptions keep;
  keep.unknown_is_occupied = false;
  OccupancyGrid g = occupancy_from_image(img, meta, keep, "t");
  EXPECT_EQ(g.at({0, 0}), OccupancyGrid::kOccupied);
  EXPECT_GT(g.at({1, 0}), 0);  // in between: a probability, as map_server does
  EXPECT_LT(g.at({1, 0}), 100);
  EXPECT_EQ(g.at({2, 0}), OccupancyGrid::kFree);
  meta.negate = true;
  g = occupancy_from_image(img, meta, keep, "t");
  EXPECT_EQ(g.at({0, 0}), OccupancyGrid::kFree);
  EXPECT_EQ(g.at({2, 0}), OccupancyGrid::kOccupied);
  meta.negate = false;
  meta.mode = RosMapMetadata::Mode::kRaw;
  img.value = {0.0, 100.0, 255.0};
  g = occupancy_from_image(img, meta, keep, "t");
  EXPECT_EQ(g.at({0, 0}), 0);
  EXPECT_EQ(g.at({1, 0}), 100);
  EXPECT_EQ(g.at({2, 0}), OccupancyGrid::kUnknown);
}

void expect_yaml_error(const std::string& yaml, const std::string& field) {
  testing::expect_input_error([&] { parse_ros_map_yaml(yaml, "bad.yaml"); }, "bad.yaml", field, yaml);
}

TEST(ParseRosMapYaml, BadInputNamesTheField) {
  const std::string ok_tail = "resolution: 0.05\norigin: [0, 0, 0]\n";
  expect_yaml_error("- just\n- a list\n", "");
  expect_yaml_error("plain text", "");
  expect_yaml_error("image: [unclosed", "yaml");
  expect_yaml_error(ok_tail, "image");
  expect_yaml_error("image: m.pgm\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: 0\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: abc\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: 1e9\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: 999\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: 0.05\nresolution: 5\norigin: [0, 0, 0]\n", "resolution");
  expect_yaml_error("image: m.pgm\nresolution: 0.05\n", "origin");
  expect_yaml_error("image: m.pgm\nresolution: 0.05\norigin: 3\n", "origin");
  expect_yaml_error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n", "origin");
  expect_yaml_error("image: m.pgm\n" + ok_tail + "mode: fancy\n", "mode");
  expect_yaml_error("image: m.pgm\n" + ok_tail + "negate: 2\n", "negate");
  expect_yaml_error("image: m.pgm\n" + ok_tail + "occupied_thresh: 1.5\n", "occupied_thresh");
  expect_yaml_error("image: m.pgm\n" + ok_tail + "free_thresh: 0.9\n", "free_thresh");
  expect_yaml_error("image: [a, b]\n" + ok_tail, "image");
}

class RosMapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hrlnav_map_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RosMapFiles, MissingImageNamesTheYamlAndField) {
  write_file_atomically(dir_ / "m.yaml", "image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  try {
    load_ros_map(dir_ / "m.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "image");
    EXPECT_NE(std::string(e.what()).find("m.yaml"), std::string::npos);
  }
}

TEST_F(RosMapFiles, TruncatedImageNamesTheImage) {
  write_file_atomically(dir_ / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  write_file_atomically(dir_ / "m.pgm", "P5\n10 10\n255\n\x01\x02\x03");
  try {
    load_ros_map(dir_ / "m.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pixels");
    EXPECT_NE(e.source().find("m.pgm"), std::string::npos);
  }
}

TEST_F(RosMapFiles, ResolutionScaleMustBePositive) {
  MapLoadOptions o;
  o.resolution_scale = 0.0;
  EXPECT_THROW(load_ros_map(kData / "small_map.yaml", o), InputError);
}

struct SharedMap {
  const char* name;
  int width;
  int height;
  double resolution;
  double origin_x;
  double origin_y;
};

TEST(SharedMaps, RealMapsLoadWithTheirSizeAndOrigin) {
  if (!fs::exists(kShared / "maps")) GTEST_SKIP() << "../shared/maps is not present";
  const SharedMap maps[] = {
      {"keti4floor", 800, 800, 0.05, -20.0, -20.0}, {"asl_office_j", 2736, 1280, 0.02, -32.16, -11.52},
      {"atc", 2800, 1200, 0.05, 0.0, 0.0},          {"house", 200, 200, 0.1, -10.0, -10.0},
      {"indoor", 101, 101, 0.25, -10.0, -10.0},     {"floor_3_0607", 949, 1430, 0.05, -9.55, -69.4},
  };
  for (const SharedMap& m : maps) {
    const fs::path yaml = kShared / "maps" / (std::string(m.name) + ".yaml");
    if (!fs::exists(yaml)) continue;
    const OccupancyGrid g = load_ros_map(yaml);
    EXPECT_EQ(g.width(), m.width) << m.name;
    EXPECT_EQ(g.height(), m.height) << m.name;
    EXPECT_DOUBLE_EQ(g.resolution(), m.resolution) << m.name;
    EXPECT_DOUBLE_EQ(g.origin().x, m.origin_x) << m.name;
    EXPECT_DOUBLE_EQ(g.origin().y, m.origin_y) << m.name;
    const auto c = g.counts();
    EXPECT_GT(c.free, g.cells().size() / 20) << m.name;
    EXPECT_GT(c.occupied, 0U) << m.name;
    EXPECT_EQ(c.unknown, 0U) << m.name;  // unknown became occupied
  }
  // The paper's preparation of the mall map: resolution x1.2, origin at the lower-left.
  MapLoadOptions paper;
  paper.resolution_scale = 1.2;
  paper.origin = Vec2{0, 0};
  const OccupancyGrid atc = load_ros_map(kShared / "maps" / "atc.yaml", paper);
  EXPECT_NEAR(atc.resolution(), 0.06, 1e-12);
  EXPECT_NEAR(atc.geometry().width_m(), 168.0, 1e-9);
}

}  // namespace
}  // namespace hrlnav

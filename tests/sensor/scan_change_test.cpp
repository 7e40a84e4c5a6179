#include "hrlnav/sensor/scan_change.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "hrlnav/core/random.hpp"
#include "hrlnav/sensor/grid_ray_caster.hpp"
#include "support/test_worlds.hpp"
#include "support/validation_error.hpp"

namespace hrlnav {
namespace {

/// A robot in a 4 m x 3 m room at (1.8, 1.5), facing +x: the far wall is 1.8 m ahead
/// of it (inside the default region, which reaches 2.1 m), and people are discs.
class RoomWithPeople : public ::testing::Test {
 protected:
  std::vector<float> scan(const std::vector<Circle>& people, double heading = 0.0, double noise = 0.0) {
    std::vector<float> out(static_cast<std::size_t>(lidar.rays()));
    lidar.scan(room, {1.8, 1.5, heading}, {people, {}}, out);
    if (noise > 0.0) lidar.add_noise(out, noise, rng);
    return out;
  }

  const GridRayCaster room{std::make_shared<const OccupancyGrid>(testing::walled_room(80, 60))};
  const Lidar lidar{LidarConfig{}};
  ScanChangeDetector detector{LidarConfig{}};
  Rng rng{5};
};

TEST_F(RoomWithPeople, RangeNoiseAloneIsNoChange) {
  const std::vector<Circle> person{{{3.0, 1.5}, 0.2}};
  detector.rest(scan(person, 0.0, 0.05));
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(detector.changed(scan(person, 0.0, 0.05), {})) << "scan " << i;
}

TEST_F(RoomWithPeople, SomeoneSteppingAsideInFrontIsAChange) {
  detector.rest(scan({{{3.0, 1.5}, 0.2}}, 0.0, 0.05));
  EXPECT_TRUE(detector.changed(scan({{{3.0, 1.9}, 0.2}}, 0.0, 0.05), {}));
  EXPECT_TRUE(detector.changed(scan({}, 0.0, 0.05), {})) << "gone";
}

TEST_F(RoomWithPeople, TheSameStepBehindTheRobotOrFarAheadIsNot) {
  detector.rest(scan({{{0.8, 1.5}, 0.2}}));
  EXPECT_FALSE(detector.changed(scan({{{0.8, 1.9}, 0.2}}), {})) << "behind";
  ScanChangeDetector near{LidarConfig{}, {.region = {0.6, 1.0, -1.0, 1.0}}};
  near.rest(scan({{{3.0, 1.5}, 0.2}}));
  EXPECT_FALSE(near.changed(scan({{{3.0, 1.9}, 0.2}}), {})) << "beyond a region that ends 1 m ahead";
}

TEST_F(RoomWithPeople, TheRobotsOwnTurnIsTurnedBack) {
  // Turning 0.08 rad moves the edges of someone 1.2 m ahead by ~10 cm across the scan:
  // a change unless the turn is accounted for.
  const std::vector<Circle> person{{{3.0, 1.5}, 0.2}};
  detector.rest(scan(person));
  const std::vector<float> turned = scan(person, 0.08);
  EXPECT_TRUE(detector.changed(turned, {}));
  EXPECT_FALSE(detector.changed(turned, {0.0, 0.0, 0.08}));
  EXPECT_FALSE(detector.changed(scan(person, -0.08), {0.0, 0.0, -0.08}));
}

TEST_F(RoomWithPeople, TheRobotsOwnCreepIsCarriedBack) {
  // Creeping 4 cm forward and 3 cm to the left while turning a little moves the edges
  // of someone 1.2 m ahead and of the room's corners by rays: no change once the
  // scan is carried back into the reference frame.
  const std::vector<Circle> person{{{3.0, 1.5}, 0.2}};
  detector.rest(scan(person, 0.0, 0.03));
  std::vector<float> crept(static_cast<std::size_t>(lidar.rays()));
  lidar.scan(room, {1.84, 1.53, 0.05}, {person, {}}, crept);
  lidar.add_noise(crept, 0.03, rng);
  EXPECT_TRUE(detector.changed(crept, {}));
  EXPECT_FALSE(detector.changed(crept, {0.04, 0.03, 0.05}));
  // Someone who steps aside meanwhile still shows.
  std::vector<float> stepped(static_cast<std::size_t>(lidar.rays()));
  lidar.scan(room, {1.84, 1.53, 0.05}, {std::vector<Circle>{{{3.0, 1.9}, 0.2}}, {}}, stepped);
  EXPECT_TRUE(detector.changed(stepped, {0.04, 0.03, 0.05}));
}

TEST_F(RoomWithPeople, NoReferenceOrAScanOfAnotherSizeIsNoChange) {
  EXPECT_FALSE(detector.has_reference());
  EXPECT_FALSE(detector.changed(scan({}), {}));
  detector.rest(scan({}));
  EXPECT_TRUE(detector.has_reference());
  EXPECT_FALSE(detector.changed(std::vector<float>(10, 0.5F), {}));
  detector.clear();
  EXPECT_FALSE(detector.changed(scan({{{3.0, 1.5}, 0.2}}), {}));
}

TEST(ScanChange, RefusesAMalformedConfigNamingTheField) {
  const auto error = [](const ScanChangeConfig& c) { return testing::validation_error(c); };
  EXPECT_NE(error({.region = {1.0, 0.5, -1.0, 1.0}}).find("region"), std::string::npos);
  EXPECT_NE(error({.change_m = 0.0}).find("change_m"), std::string::npos);
  EXPECT_NE(error({.min_rays = 0}).find("min_rays"), std::string::npos);
  EXPECT_EQ(error({}), "accepted");
  EXPECT_THROW(ScanChangeDetector(LidarConfig{}, {.change_m = -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

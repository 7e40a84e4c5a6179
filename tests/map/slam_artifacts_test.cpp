#include "hrlnav/map/slam_artifacts.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "hrlnav/map/distance_transform.hpp"

namespace hrlnav {
namespace {

/// A 10 m room at 0.05 m with 0.25 m walls and one pillar.
OccupancyGrid room() {
  OccupancyGrid g(GridGeometry{200, 200, 0.05, {0, 0}});
  g.fill_rect({0, 0}, {199, 4}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 195}, {199, 199}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 0}, {4, 199}, OccupancyGrid::kOccupied);
  g.fill_rect({195, 0}, {199, 199}, OccupancyGrid::kOccupied);
  g.fill_rect({90, 90}, {109, 109}, OccupancyGrid::kOccupied);
  return g;
}

TEST(SlamArtifacts, OffDrawsNothingAndChangesNothing) {
  OccupancyGrid g = room();
  Rng rng(1), untouched(1);
  add_slam_artifacts(g, {}, rng);
  EXPECT_EQ(g.cells(), room().cells());
  EXPECT_EQ(rng.uniform(), untouched.uniform()) << "generated worlds keep their draws when the artifacts are off";
}

/// Share of the free cells of `before` within `band` cells of a wall that `after`
/// made obstacles; expects none farther out to have changed.
double added_share_within(const OccupancyGrid& before, const OccupancyGrid& after, float band) {
  const std::vector<float> d = distance_to_obstacles(before);
  int region = 0, added = 0;
  for (std::size_t i = 0; i < after.cells().size(); ++i) {
    if (before.cells()[i] == OccupancyGrid::kOccupied) continue;
    region += d[i] <= band ? 1 : 0;
    if (after.cells()[i] == OccupancyGrid::kOccupied) {
      ++added;
      EXPECT_LE(d[i], band) << "cell " << i << " changed " << d[i] << " cells from any wall";
    }
  }
  return static_cast<double>(added) / region;
}

TEST(SlamArtifacts, RaggedEdgesGrowOnlyBesideWallsAndAboutAsOftenAsAsked) {
  const OccupancyGrid before = room();
  OccupancyGrid g = before;
  Rng rng(2);
  SlamArtifactsConfig c;
  c.ragged = 0.3;
  c.ragged_passes = 1;
  add_slam_artifacts(g, c, rng);
  EXPECT_NEAR(added_share_within(before, g, 1.0F), 0.3, 0.04);  // 1 cell: the walls' 4-neighbours
}

TEST(SlamArtifacts, SpeckleStaysInItsBandAndClutterMatchesTheFreeArea) {
  const OccupancyGrid before = room();
  OccupancyGrid g = before;
  Rng rng(3);
  SlamArtifactsConfig c;
  c.speckle = 0.02;
  c.speckle_band_m = 0.5;
  add_slam_artifacts(g, c, rng);
  EXPECT_NEAR(added_share_within(before, g, 10.0F), 0.02, 0.006);  // 0.5 m

  // Clutter: 2 blobs per 100 m² over the room's ~89 m² of free space.
  OccupancyGrid cluttered = before;
  SlamArtifactsConfig k;
  k.clutter_per_100m2 = 2.0;
  k.clutter_size_min_m = k.clutter_size_max_m = 0.2;  // 4 x 4 cells each
  add_slam_artifacts(cluttered, k, rng);
  const auto occupied = [](const OccupancyGrid& x) { return x.counts().occupied; };
  const std::size_t added = occupied(cluttered) - occupied(before);
  EXPECT_GT(added, 0U);
  EXPECT_LE(added, 2U * 16U);  // two blobs, overlapping each other at most
  // Each blob starts 1.5 m or more from the walls (clutter_clearance_m): none closes a passage.
  const std::vector<float> d = distance_to_obstacles(before);
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (cluttered.cells()[i] != before.cells()[i]) EXPECT_GE(d[i], 30.0F - 4.0F) << "cell " << i;
  }
}

TEST(SlamArtifacts, AShareOfTheWorldsGetsThemAndTheRestStayAsDrawn) {
  SlamArtifactsConfig c;
  c.ragged = 0.3;
  c.probability = 0.4;
  Rng rng(4);
  int changed = 0;
  const int worlds = 200;
  for (int i = 0; i < worlds; ++i) {
    OccupancyGrid g = room();
    add_slam_artifacts(g, c, rng);
    changed += g.cells() != room().cells() ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(changed) / worlds, 0.4, 0.1);
  c.probability = 1.5;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(SlamArtifacts, SameSeedSameMapAndBadValuesAreNamed) {
  SlamArtifactsConfig c;
  c.ragged = 0.2;
  c.speckle = 0.01;
  c.clutter_per_100m2 = 1.0;
  OccupancyGrid a = room(), b = room();
  Rng ra(9), rb(9);
  add_slam_artifacts(a, c, ra);
  add_slam_artifacts(b, c, rb);
  EXPECT_EQ(a.cells(), b.cells());
  EXPECT_NE(a.cells(), room().cells());
  c.speckle = 1.5;
  try {
    c.validate();
    ADD_FAILURE() << "a speckle probability of 1.5 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speckle"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hrlnav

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

/// Distance (cells) from each cell to the nearest obstacle of `g`.
std::vector<float> clearance(const OccupancyGrid& g) {
  std::vector<std::uint8_t> wall(g.cells().size());
  for (std::size_t i = 0; i < wall.size(); ++i) wall[i] = g.cells()[i] == OccupancyGrid::kOccupied ? 1 : 0;
  return distance_transform(g.width(), g.height(), wall);
}

TEST(SlamArtifacts, OffDrawsNothingAndChangesNothing) {
  OccupancyGrid g = room();
  Rng rng(1), untouched(1);
  add_slam_artifacts(g, {}, rng);
  EXPECT_EQ(g.cells(), room().cells());
  EXPECT_EQ(rng.uniform(), untouched.uniform()) << "generated worlds keep their draws when the artifacts are off";
}

TEST(SlamArtifacts, RaggedEdgesGrowOnlyBesideWallsAndAboutAsOftenAsAsked) {
  const OccupancyGrid before = room();
  const std::vector<float> d = clearance(before);
  OccupancyGrid g = before;
  Rng rng(2);
  SlamArtifactsConfig c;
  c.ragged = 0.3;
  c.ragged_passes = 1;
  add_slam_artifacts(g, c, rng);
  int edge = 0, grown = 0;
  for (std::size_t i = 0; i < g.cells().size(); ++i) {
    if (before.cells()[i] == OccupancyGrid::kOccupied) continue;
    const bool touches = d[i] <= 1.0F;  // a 4-neighbour of a wall
    edge += touches ? 1 : 0;
    if (g.cells()[i] == OccupancyGrid::kOccupied) {
      ++grown;
      EXPECT_TRUE(touches) << "cell " << i << " grew away from any wall";
    }
  }
  EXPECT_NEAR(static_cast<double>(grown) / edge, 0.3, 0.04);
}

TEST(SlamArtifacts, SpeckleStaysInItsBandAndClutterMatchesTheFreeArea) {
  const OccupancyGrid before = room();
  const std::vector<float> d = clearance(before);
  OccupancyGrid g = before;
  Rng rng(3);
  SlamArtifactsConfig c;
  c.speckle = 0.02;
  c.speckle_band_m = 0.5;
  add_slam_artifacts(g, c, rng);
  int in_band = 0, specks = 0;
  for (std::size_t i = 0; i < g.cells().size(); ++i) {
    if (before.cells()[i] == OccupancyGrid::kOccupied) continue;
    in_band += d[i] <= 10.0F ? 1 : 0;  // 0.5 m
    if (g.cells()[i] == OccupancyGrid::kOccupied) {
      ++specks;
      EXPECT_LE(d[i], 10.0F) << "a speck outside the band";
    }
  }
  EXPECT_NEAR(static_cast<double>(specks) / in_band, 0.02, 0.006);

  // Clutter: 2 blobs per 100 m² over the room's ~89 m² of free space.
  OccupancyGrid cluttered = before;
  SlamArtifactsConfig k;
  k.clutter_per_100m2 = 2.0;
  k.clutter_size_min_m = k.clutter_size_max_m = 0.2;  // 4 x 4 cells each
  add_slam_artifacts(cluttered, k, rng);
  const auto occupied = [](const OccupancyGrid& x) { return x.counts().occupied; };
  const std::size_t added = occupied(cluttered) - occupied(before);
  EXPECT_GT(added, 0U);
  EXPECT_LE(added, 2U * 16U);  // two blobs, overlapping walls or each other at most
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

#include "hrlnav/map/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hrlnav/core/random.hpp"

namespace hrlnav {
namespace {

TEST(DistanceTransform, MatchesBruteForceOnRandomMasks) {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const auto w = static_cast<int>(rng.uniform_int(1, 40));
    const auto h = static_cast<int>(rng.uniform_int(1, 40));
    const double density = rng.uniform(0.0, 0.2);
    std::vector<std::uint8_t> sites(static_cast<std::size_t>(w * h));
    for (auto& s : sites) s = rng.bernoulli(density) ? 1 : 0;
    const std::vector<float> d2 = squared_distance_transform(w, h, sites);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double best = std::numeric_limits<double>::infinity();
        for (int sy = 0; sy < h; ++sy) {
          for (int sx = 0; sx < w; ++sx) {
            if (sites[static_cast<std::size_t>(sy * w + sx)] != 0) {
              best = std::min(best, static_cast<double>((x - sx) * (x - sx) + (y - sy) * (y - sy)));
            }
          }
        }
        ASSERT_EQ(static_cast<double>(d2[static_cast<std::size_t>(y * w + x)]), best)
            << "trial " << trial << " at " << x << "," << y;
      }
    }
  }
}

TEST(DistanceTransform, SingleSiteGivesEuclideanDistance) {
  std::vector<std::uint8_t> sites(25, 0);
  sites[12] = 1;  // centre of 5x5
  const auto d = distance_transform(5, 5, sites);
  EXPECT_FLOAT_EQ(d[0], static_cast<float>(std::sqrt(8.0)));
  EXPECT_FLOAT_EQ(d[12], 0.0F);
  EXPECT_FLOAT_EQ(d[14], 2.0F);
}

TEST(DistanceTransform, RejectsMismatchedMask) {
  std::vector<std::uint8_t> sites(10, 0);
  EXPECT_THROW(distance_transform(3, 3, sites), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/sensor/scan_noise.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "hrlnav/core/random.hpp"
#include "hrlnav/sensor/grid_ray_caster.hpp"
#include "hrlnav/sensor/lidar.hpp"
#include "support/test_worlds.hpp"

namespace hrlnav {
namespace {

TEST(ScanNoise, ReadsTheNoiseOffAScanOfARoom) {
  // A 4 m x 3 m room seen from off its centre: walls, corners, rays at every angle.
  const GridRayCaster room(std::make_shared<const OccupancyGrid>(testing::walled_room(80, 60)));
  const Lidar lidar{LidarConfig{}};
  std::vector<float> clean(static_cast<std::size_t>(lidar.rays()));
  lidar.scan(room, {1.5, 1.2, 0.4}, {}, clean);
  EXPECT_LT(*estimate_range_noise(clean, 3.0), 0.003) << "a noiseless scan";
  Rng rng(3);
  for (const double sigma : {0.01, 0.03, 0.05}) {
    std::vector<float> noisy = clean;
    lidar.add_noise(noisy, sigma, rng);
    const auto estimate = estimate_range_noise(noisy, 3.0);
    ASSERT_TRUE(estimate.has_value());
    EXPECT_NEAR(*estimate, sigma, 0.2 * sigma) << "sigma " << sigma;
  }
}

TEST(ScanNoise, NoEstimateFromTooFewRays) {
  std::vector<float> scan(512, 25.0F);  // nothing within range
  EXPECT_FALSE(estimate_range_noise(scan, 3.0).has_value());
  for (int i = 0; i < 20; ++i) scan[static_cast<std::size_t>(i)] = 1.0F;
  EXPECT_FALSE(estimate_range_noise(scan, 3.0).has_value()) << "18 triples, fewer than 32";
  EXPECT_TRUE(estimate_range_noise(scan, 3.0, 10).has_value());
  EXPECT_FALSE(estimate_range_noise({}, 3.0).has_value());
}

}  // namespace
}  // namespace hrlnav

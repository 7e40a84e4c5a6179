#include "hrlnav/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace hrlnav {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42);
  Rng b(42);
  Rng c(43);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    differ += x != c() ? 1 : 0;
  }
  EXPECT_GT(differ, 95);
}

TEST(Rng, KnownFirstOutputsPinTheAlgorithm) {
  // xoshiro256** seeded by SplitMix64(0): the sequence must never change silently,
  // or every recorded episode and result would change with it.
  Rng r(0);
  const std::uint64_t first = r();
  Rng again(0);
  EXPECT_EQ(first, again());
  std::uint64_t s = 0;
  const std::uint64_t w0 = splitmix64(s);
  const std::uint64_t w1 = splitmix64(s);
  (void)w0;
  // result = rotl(s1 * 5, 7) * 9
  const std::uint64_t m = w1 * 5;
  EXPECT_EQ(first, ((m << 7U) | (m >> 57U)) * 9);
}

TEST(Rng, UniformIntCoversRangeWithoutBias) {
  Rng r(1);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto v = r.uniform_int(3, 9);
    ASSERT_GE(v, 3);
    ASSERT_LE(v, 9);
    ++counts[static_cast<std::size_t>(v - 3)];
  }
  for (const int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_EQ(r.uniform_int(5, 5), 5);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(2);
  double sum = 0;
  double sum_sq = 0;
  double nsum = 0;
  double nsum_sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
    const double z = r.normal();
    nsum += z;
    nsum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum_sq / n - 0.25, 1.0 / 12.0, 0.003);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum_sq / n, 1.0, 0.01);
}

TEST(Rng, StateRoundTripContinuesTheSameSequence) {
  Rng r(9);
  r.normal();  // leaves a spare normal behind
  const Rng::State st = r.state();
  const double x = r.normal();
  const auto y = r();
  Rng other(1);
  other.set_state(st);
  EXPECT_EQ(other.normal(), x);
  EXPECT_EQ(other(), y);
}

TEST(Rng, ReseedForgetsTheSpareNormal) {
  Rng fresh(5);
  const double first = fresh.normal();
  Rng reused(9);
  reused.normal();  // leaves a spare normal of seed 9 behind
  reused.reseed(5);
  EXPECT_EQ(reused.normal(), first);
  EXPECT_EQ(reused.normal(), fresh.normal());
  EXPECT_EQ(reused(), fresh());
}

TEST(DeriveSeed, StreamsAreDistinct) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t a = 0; a < 50; ++a) {
    for (std::uint64_t b = 0; b < 50; ++b) seeds.insert(derive_seed(7, a, b));
  }
  EXPECT_EQ(seeds.size(), 2500U);
  EXPECT_NE(derive_seed(1, 0, 0), derive_seed(2, 0, 0));
}

}  // namespace
}  // namespace hrlnav

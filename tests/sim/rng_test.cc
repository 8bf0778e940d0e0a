// Tests for sim/rng.h.
#include "sim/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace odolab::sim {
namespace {

TEST(RngTest, SameSeedAndStreamGiveTheSameNumbers) {
  Rng a(42, "lidar");
  Rng b(42, "lidar");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
}

TEST(RngTest, StreamsAndSeedsAreIndependent) {
  Rng lidar(42, "lidar");
  Rng wheels(42, "wheels");
  Rng other_seed(43, "lidar");
  int equal_streams = 0;
  int equal_seeds = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = lidar.NextU64();
    equal_streams += x == wheels.NextU64();
    equal_seeds += x == other_seed.NextU64();
  }
  EXPECT_EQ(equal_streams, 0);
  EXPECT_EQ(equal_seeds, 0);
}

// The numbers are pinned: a change here changes every noisy output of every run.
TEST(RngTest, FirstOutputsArePinned) {
  Rng rng(1, "lidar");
  std::uint64_t hash = 0;
  for (int i = 0; i < 100; ++i) hash = hash * 31 + rng.NextU64();
  constexpr std::uint64_t kPinned = 0xab64a69f6a6d3a88ULL;
  EXPECT_EQ(hash, kPinned) << "actual 0x" << std::hex << hash;
}

// Sample moments against their exact values, with bounds of 5 standard errors.
TEST(RngTest, UniformAndNormalHaveTheRightMoments) {
  Rng rng(7, "moments");
  constexpr int kSamples = 200000;
  double u_sum = 0, u_sq = 0, n_sum = 0, n_sq = 0, n_4th = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    u_sum += u;
    u_sq += u * u;
    const double n = rng.Normal();
    n_sum += n;
    n_sq += n * n;
    n_4th += n * n * n * n;
  }
  const double five_se = 5.0 / std::sqrt(kSamples);
  EXPECT_NEAR(u_sum / kSamples, 0.5, five_se * std::sqrt(1.0 / 12.0));
  EXPECT_NEAR(u_sq / kSamples, 1.0 / 3.0, five_se * std::sqrt(4.0 / 45.0));
  EXPECT_NEAR(n_sum / kSamples, 0.0, five_se);
  EXPECT_NEAR(n_sq / kSamples, 1.0, five_se * std::sqrt(2.0));
  EXPECT_NEAR(n_4th / kSamples, 3.0, five_se * std::sqrt(96.0));
}

}  // namespace
}  // namespace odolab::sim

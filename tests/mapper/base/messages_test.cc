// Tests for mapper/base/messages.h.
#include "mapper/base/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace odolab::base {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The LDS-01's limits, the minimum moved to 0.125 m so that both bounds are exact floats.
LaserScan Lds01() {
  LaserScan scan;
  scan.range_min_m = 0.125;
  scan.range_max_m = 3.5;
  return scan;
}

TEST(MessagesTest, AReturnLiesWithinTheLimitsBoundsIncluded) {
  const LaserScan scan = Lds01();
  // The bounds count, as sensor_msgs/LaserScan reads them (the LiDAR clamps noisy readings
  // there, so a clamped reading is a return both when drawn and when mapped).
  EXPECT_TRUE(IsReturn(0.125f, scan));
  EXPECT_TRUE(IsReturn(1.0f, scan));
  EXPECT_TRUE(IsReturn(3.5f, scan));
  EXPECT_FALSE(IsReturn(std::nextafter(0.125f, 0.0f), scan));
}

TEST(MessagesTest, NoReturnsAndNoReadingsAreNotReturns) {
  const LaserScan scan = Lds01();
  for (const float r : {kInf, 0.0f, std::nanf(""), 0.05f, std::nextafter(3.5f, 4.0f), -1.0f}) {
    EXPECT_FALSE(IsReturn(r, scan)) << r;
  }
  // With no minimum (CARMEN logs), 0.0 is still no reading.
  EXPECT_FALSE(IsReturn(0.0f, 0.0, 80.0));
  EXPECT_TRUE(IsReturn(0.01f, 0.0, 80.0));
}

TEST(MessagesTest, OnlyInfinityOrBeyondTheMaximumSaysNothingWithinRange) {
  const LaserScan scan = Lds01();
  EXPECT_TRUE(IsNothingWithinRange(kInf, scan));
  EXPECT_TRUE(IsNothingWithinRange(4.0f, scan));
  for (const float r : {0.0f, std::nanf(""), 0.05f, 1.0f, 3.5f}) {
    EXPECT_FALSE(IsNothingWithinRange(r, scan)) << r;
  }
}

}  // namespace
}  // namespace odolab::base

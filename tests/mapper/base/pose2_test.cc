// Tests for mapper/base/pose2.h.
#include "mapper/base/pose2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace odolab::base {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-12;  // a few roundings of unit-sized numbers

TEST(Pose2Test, ApplyTurnsThenMoves) {
  // A quarter turn maps x onto y: the point (1, 0) of a frame at (2, 3) facing +y is (2, 4).
  const Pose2 frame{2.0, 3.0, kPi / 2};
  const Eigen::Vector2d p = frame.Apply({1.0, 0.0});
  EXPECT_NEAR(p.x(), 2.0, kTolerance);
  EXPECT_NEAR(p.y(), 4.0, kTolerance);
  const Eigen::Vector2d v = frame.Rotate({1.0, 0.0});
  EXPECT_NEAR(v.x(), 0.0, kTolerance);
  EXPECT_NEAR(v.y(), 1.0, kTolerance);
}

TEST(Pose2Test, ToLocalUndoesApply) {
  const Pose2 frame{-1.5, 0.25, 2.5};
  const Eigen::Vector2d local{0.7, -0.3};
  const Eigen::Vector2d back = frame.ToLocal(frame.Apply(local));
  EXPECT_NEAR(back.x(), local.x(), kTolerance);
  EXPECT_NEAR(back.y(), local.y(), kTolerance);
}

TEST(Pose2Test, ComposeWithInverseIsTheIdentity) {
  for (const Pose2& a : {Pose2{1.0, 2.0, 0.3}, Pose2{-4.0, 0.5, -3.0}, Pose2{0.0, 0.0, kPi}}) {
    for (const Pose2& identity : {a.Compose(a.Inverse()), a.Inverse().Compose(a)}) {
      EXPECT_NEAR(identity.x_m, 0.0, kTolerance);
      EXPECT_NEAR(identity.y_m, 0.0, kTolerance);
      EXPECT_NEAR(identity.yaw_rad, 0.0, kTolerance);
    }
  }
}

TEST(Pose2Test, ComposeIsAssociative) {
  const Pose2 a{1.0, -2.0, 0.4}, b{0.3, 0.9, -1.2}, c{-0.5, 0.1, 2.9};
  const Pose2 left = a.Compose(b).Compose(c);
  const Pose2 right = a.Compose(b.Compose(c));
  EXPECT_NEAR(left.x_m, right.x_m, kTolerance);
  EXPECT_NEAR(left.y_m, right.y_m, kTolerance);
  EXPECT_NEAR(WrapAngle(left.yaw_rad - right.yaw_rad), 0.0, kTolerance);
}

TEST(Pose2Test, InterpolateTurnsTheShortWayAndWraps) {
  // From 170 deg to -170 deg is 20 deg through 180, not 340 back through 0.
  const Pose2 a{0.0, 0.0, 170.0 * kPi / 180}, b{2.0, -4.0, -170.0 * kPi / 180};
  const Pose2 mid = Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.x_m, 1.0, kTolerance);
  EXPECT_NEAR(mid.y_m, -2.0, kTolerance);
  EXPECT_NEAR(std::abs(mid.yaw_rad), kPi, kTolerance);
  const Pose2 later = Interpolate(a, b, 0.75);
  EXPECT_NEAR(later.yaw_rad, -175.0 * kPi / 180, kTolerance);
  EXPECT_NEAR(Interpolate(a, b, 0.75, /*wrap=*/false).yaw_rad, 185.0 * kPi / 180, kTolerance);
  EXPECT_EQ(Interpolate(a, b, 0.0), a);
}

TEST(Pose2Test, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  EXPECT_NEAR(WrapAngle(3 * kPi + 0.5), -kPi + 0.5, kTolerance);
}

// The shortcut for angles already in range returns exactly what the remainder formula does, at
// the ends of the range and next to them, and everywhere else.
TEST(Pose2Test, WrapAngleEqualsTheRemainderFormulaBitForBit) {
  const auto formula = [](double a) {
    double wrapped = std::remainder(a, 2.0 * kPi);
    if (wrapped <= -kPi) wrapped += 2.0 * kPi;
    return wrapped;
  };
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300};
  for (const double edge : {kPi, -kPi, 2 * kPi, -2 * kPi, 3 * kPi, -3 * kPi}) {
    double up = edge, down = edge;
    for (int i = 0; i < 4; ++i) {
      angles.push_back(up);
      angles.push_back(down);
      up = std::nextafter(up, INFINITY);
      down = std::nextafter(down, -INFINITY);
    }
  }
  for (int i = -20000; i <= 20000; ++i) angles.push_back(i * 1e-3 + 1e-7 * (i % 7));
  for (const double a : angles) {
    const double want = formula(a);
    const double got = WrapAngle(a);
    EXPECT_EQ(std::memcmp(&want, &got, sizeof got), 0) << a;
  }
  EXPECT_TRUE(std::isnan(WrapAngle(NAN)));
}

}  // namespace
}  // namespace odolab::base

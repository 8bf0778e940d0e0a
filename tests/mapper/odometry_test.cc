// Tests for mapper/odometry.h against closed-form arcs.
#include "mapper/odometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace odolab::mapper {
namespace {

constexpr double kSeparation = 0.287;

TEST(OdometryTest, TickDeltaCrossesTheInt32WrapBothWays) {
  EXPECT_EQ(TickDelta(10, 25), 15);
  EXPECT_EQ(TickDelta(25, 10), -15);
  EXPECT_EQ(TickDelta(2147483600, -2147483600), 96);
  EXPECT_EQ(TickDelta(-2147483600, 2147483600), -96);
}

// A circle of radius R driven through angle theta: the exact end pose from (0, 0, 0).
base::Pose2 ArcEnd(double radius, double theta) {
  return {radius * std::sin(theta), radius * (1.0 - std::cos(theta)), base::WrapAngle(theta)};
}

// Integrates an arc of radius R through theta in n equal steps.
base::Pose2 Integrate(double radius, double theta, int steps, Integration integration) {
  // Wheel travel for the arc: left on R - b/2, right on R + b/2.
  const double ds_left = (radius - kSeparation / 2) * theta / steps;
  const double ds_right = (radius + kSeparation / 2) * theta / steps;
  base::Pose2 pose;
  for (int i = 0; i < steps; ++i)
    pose = IntegrateStep(pose, ds_left, ds_right, kSeparation, integration);
  return pose;
}

double PositionError(const base::Pose2& a, const base::Pose2& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

TEST(OdometryTest, ExactArcIsExactForAnyStep) {
  for (const int steps : {1, 3, 10, 1000}) {
    const base::Pose2 pose = Integrate(0.5, 1.2, steps, Integration::kExactArc);
    const base::Pose2 truth = ArcEnd(0.5, 1.2);
    EXPECT_LT(PositionError(pose, truth), 1e-12) << steps;
    EXPECT_NEAR(pose.yaw_rad, truth.yaw_rad, 1e-12);
  }
  // A straight line (infinite radius) too.
  const base::Pose2 straight = IntegrateStep({}, 1.0, 1.0, kSeparation, Integration::kExactArc);
  EXPECT_DOUBLE_EQ(straight.x_m, 1.0);
  EXPECT_DOUBLE_EQ(straight.y_m, 0.0);
}

// Halving the step halves Euler's error (first order) and quarters the midpoint rule's (second
// order); the heading is exact for all three (it is linear in the wheel travel).
TEST(OdometryTest, ErrorShrinksWithTheStepAtEachMethodsOrder) {
  const double radius = 0.8;
  const double theta = 2.0;
  const base::Pose2 truth = ArcEnd(radius, theta);
  for (const int steps : {8, 16, 32}) {
    const double euler = PositionError(Integrate(radius, theta, steps, Integration::kEuler), truth);
    const double euler_half =
        PositionError(Integrate(radius, theta, 2 * steps, Integration::kEuler), truth);
    const double mid =
        PositionError(Integrate(radius, theta, steps, Integration::kMidpoint), truth);
    const double mid_half =
        PositionError(Integrate(radius, theta, 2 * steps, Integration::kMidpoint), truth);
    EXPECT_NEAR(euler / euler_half, 2.0, 0.1) << steps;
    EXPECT_NEAR(mid / mid_half, 4.0, 0.1) << steps;
    EXPECT_LT(mid, euler);
  }
  // The closed forms per unit net displacement (calibration.md section 0): Euler dtheta / 2, the
  // midpoint rule dtheta^2 / 24, for a step's heading change dtheta. (Each step's error vector
  // turns with the path, so they add up along the chord, not along the arc.)
  const int steps = 64;
  const double dtheta = theta / steps;
  const double distance = 2.0 * radius * std::sin(theta / 2.0);
  const double euler = PositionError(Integrate(radius, theta, steps, Integration::kEuler), truth);
  const double mid = PositionError(Integrate(radius, theta, steps, Integration::kMidpoint), truth);
  EXPECT_NEAR(euler / distance, dtheta / 2.0, 0.01 * dtheta / 2.0);
  EXPECT_NEAR(mid / distance, dtheta * dtheta / 24.0, 0.01 * dtheta * dtheta / 24.0);
}

TEST(OdometryTest, EncoderStreamReproducesAnArcToTheQuantisation) {
  OdometryOptions options;
  options.integration = Integration::kExactArc;
  Odometry odometry(options);
  const double radius = 1.0;
  const double per_tick = 2.0 * M_PI * options.wheel_radius_left_m / options.ticks_per_rev;
  // Ticks of a 90-degree arc at 30 Hz over 10 s, starting near INT32_MAX to wrap on the way.
  const std::int32_t left0 = 2147483647 - 500;
  const std::int32_t right0 = 12;
  for (int k = 0; k <= 300; ++k) {
    const double theta = M_PI / 2.0 * k / 300.0;
    const auto left =
        static_cast<std::int64_t>(std::floor((radius - kSeparation / 2) * theta / per_tick));
    const auto right =
        static_cast<std::int64_t>(std::floor((radius + kSeparation / 2) * theta / per_tick));
    odometry.Update({k / 30.0,
                     static_cast<std::int32_t>(static_cast<std::uint32_t>(left0) +
                                               static_cast<std::uint32_t>(left)),
                     static_cast<std::int32_t>(right0 + right)});
  }
  const base::Pose2 truth = ArcEnd(radius, M_PI / 2.0);
  // One tick each way is 51 um of wheel travel.
  EXPECT_LT(PositionError(odometry.pose(), truth), 2 * per_tick);
  EXPECT_NEAR(odometry.pose().yaw_rad, truth.yaw_rad, 2 * per_tick / kSeparation);
  EXPECT_GT(odometry.left_ticks(), 500);  // it wrapped and kept counting
}

TEST(OdometryTest, TheFirstSampleOnlySetsTheBaseline) {
  Odometry odometry({}, {1.0, 2.0, 0.5});
  odometry.Update({0.0, 123456, -999});
  EXPECT_EQ(odometry.pose(), (base::Pose2{1.0, 2.0, 0.5}));
  EXPECT_EQ(odometry.left_ticks(), 0);
}

}  // namespace
}  // namespace odolab::mapper

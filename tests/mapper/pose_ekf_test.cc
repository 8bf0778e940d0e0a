// Tests for mapper/pose_ekf.h: the chi-square table against its closed-form CDFs, the noise model
// against its closed form, and the filter's consistency (NEES, NIS) by Monte Carlo on a robot
// whose wheels err exactly as the model says (Bar-Shalom, Li & Kirubarajan, "Estimation with
// Applications to Tracking and Navigation", sec. 5.4).
#include "mapper/pose_ekf.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "mapper/odometry.h"

namespace odolab::mapper {
namespace {

constexpr double kSeparation = 0.287;

TEST(PoseEkfTest, ChiSquareQuantilesMatchTheirClosedFormCdfs) {
  for (double p : {0.005, 0.025, 0.95, 0.975, 0.99, 0.995}) {
    // dof 2: the CDF is 1 - exp(-x / 2).
    EXPECT_NEAR(1.0 - std::exp(-ChiSquareQuantile(2, p) / 2.0), p, 1e-5) << p;
    // dof 1: erf(sqrt(x / 2)).
    EXPECT_NEAR(std::erf(std::sqrt(ChiSquareQuantile(1, p) / 2.0)), p, 1e-4) << p;
    // dof 3: erf(sqrt(x / 2)) - sqrt(2 x / pi) exp(-x / 2).
    const double x = ChiSquareQuantile(3, p);
    EXPECT_NEAR(
        std::erf(std::sqrt(x / 2.0)) - std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-x / 2.0),
        p, 1e-5)
        << p;
  }
  EXPECT_THROW(ChiSquareQuantile(4, 0.95), std::invalid_argument);
  EXPECT_THROW(ChiSquareQuantile(3, 0.9), std::invalid_argument);
}

TEST(PoseEkfTest, WithoutCorrectionsTheMeanIsTheOdometry) {
  PoseEkfOptions options;
  options.wheel_noise_m_per_sqrt_m = 0.01;
  const base::Pose2 start{1.0, -2.0, 0.3};
  PoseEkf ekf(options, start, Eigen::Matrix3d::Identity() * 1e-6);
  base::Pose2 odometry = start;
  for (int i = 0; i < 200; ++i) {
    const double ds_l = 0.004 + 0.001 * std::sin(i * 0.1);
    const double ds_r = 0.005;
    const base::Pose2 next =
        IntegrateStep(odometry, ds_l, ds_r, kSeparation, Integration::kMidpoint);
    ekf.Predict(odometry.Inverse().Compose(next));
    odometry = next;
  }
  EXPECT_NEAR(ekf.pose().x_m, odometry.x_m, 1e-12);
  EXPECT_NEAR(ekf.pose().y_m, odometry.y_m, 1e-12);
  EXPECT_NEAR(ekf.pose().yaw_rad, odometry.yaw_rad, 1e-12);
  // The covariance grew and stayed symmetric positive definite.
  const Eigen::Matrix3d p = ekf.covariance();
  EXPECT_LT((p - p.transpose()).norm(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p).eigenvalues().minCoeff(), 0.0);
}

TEST(PoseEkfTest, TheIncrementCovarianceOfAStraightStepIsTheWheelsClosedForm) {
  PoseEkfOptions options;
  options.wheel_separation_m = kSeparation;
  options.wheel_noise_m_per_sqrt_m = 0.02;
  options.wheel_slip_fraction = 0.05;
  options.tick_m = 2.0 * std::numbers::pi * 0.033 / 4096;
  const PoseEkf ekf(options, {}, Eigen::Matrix3d::Zero());
  const double ds = 0.01;
  // Each wheel's variance; ds = (r + l) / 2, dyaw = (r - l) / b, dy = ds dyaw / 2 to first order.
  const double v = 0.02 * 0.02 * ds + 0.05 * 0.05 * ds * ds + options.tick_m * options.tick_m / 6;
  const double var_yaw = 2.0 * v / (kSeparation * kSeparation);
  const Eigen::Matrix3d q = ekf.IncrementCovariance({ds, 0.0, 0.0});
  EXPECT_NEAR(q(0, 0), v / 2.0, 1e-18);
  EXPECT_NEAR(q(1, 1), ds * ds / 4.0 * var_yaw, 1e-18);
  EXPECT_NEAR(q(2, 2), var_yaw, 1e-15);
  EXPECT_NEAR(q(1, 2), ds / 2.0 * var_yaw, 1e-18);
  EXPECT_NEAR(q(0, 1), 0.0, 1e-18);
  EXPECT_NEAR(q(0, 2), 0.0, 1e-18);
  // An in-place turn: ds = 0, each wheel travels b / 2 dyaw.
  const double dyaw = 0.05;
  const double w = 0.02 * 0.02 * kSeparation / 2.0 * dyaw +
                   std::pow(0.05 * kSeparation / 2.0 * dyaw, 2) +
                   options.tick_m * options.tick_m / 6;
  EXPECT_NEAR(ekf.IncrementCovariance({0.0, 0.0, dyaw})(2, 2),
              2.0 * w / (kSeparation * kSeparation), 1e-15);
}

TEST(PoseEkfTest, TwoEqualEstimatesOfThePoseMeetHalfway) {
  const Eigen::Matrix3d p = Eigen::Vector3d(0.04, 0.01, 0.02).asDiagonal();
  PoseEkf ekf({}, {0.0, 0.0, 0.1}, p);
  const CorrectionResult result = ekf.CorrectPose({0.2, -0.1, 0.3}, p);
  EXPECT_TRUE(result.accepted);
  EXPECT_NEAR(ekf.pose().x_m, 0.1, 1e-12);
  EXPECT_NEAR(ekf.pose().y_m, -0.05, 1e-12);
  EXPECT_NEAR(ekf.pose().yaw_rad, 0.2, 1e-12);
  EXPECT_LT((ekf.covariance() - p / 2.0).norm(), 1e-12);
  // The innovation (0.2, -0.1, 0.2) against P + R = 2P.
  EXPECT_NEAR(result.nis, 0.04 / 0.08 + 0.01 / 0.02 + 0.04 / 0.04, 1e-12);
}

TEST(PoseEkfTest, TheGateRejectsARangeBiasedByAnObstacle) {
  PoseEkfOptions options;
  options.range_stddev_m = 0.05;
  const Eigen::Matrix3d p = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  PoseEkf ekf(options, {1.0, 0.0, 0.0}, p);
  const Eigen::Vector2d anchor(4.0, 4.0);  // 5 m away
  const CorrectionResult biased = ekf.CorrectRange(anchor, 5.4);
  EXPECT_FALSE(biased.accepted);
  EXPECT_NEAR(biased.nis, 0.16 / (1e-4 + 0.0025), 1e-9);  // H P H^T = 1e-4 (a unit direction)
  EXPECT_EQ(ekf.pose(), (base::Pose2{1.0, 0.0, 0.0}));
  const CorrectionResult fine = ekf.CorrectRange(anchor, 5.05);
  EXPECT_TRUE(fine.accepted);
  EXPECT_NEAR(fine.nis, 0.0025 / 0.0026, 1e-9);
  // Moved 0.05 * 1e-4 / 2.6e-3 away from the anchor, along the line to it.
  const double moved = 0.05 * 1e-4 / 2.6e-3;
  EXPECT_NEAR(ekf.pose().x_m, 1.0 - 0.6 * moved, 1e-12);
  EXPECT_NEAR(ekf.pose().y_m, -0.8 * moved, 1e-12);
}

// With the heading from the gyro, the increment's heading is the gyro's and its distance the
// wheels': the closed form of the midpoint step and of its covariance.
TEST(PoseEkfTest, TheGyroGivesTheHeadingAndTheWheelsTheDistance) {
  PoseEkfOptions options;
  options.wheel_separation_m = kSeparation;
  options.wheel_noise_m_per_sqrt_m = 0.1;
  options.gyro_noise_rad_per_sqrt_s = 0.002;
  PoseEkf ekf(options, {1.0, 2.0, 0.5}, Eigen::Matrix3d::Zero());
  // The wheels say 0.1 m and a 0.3 rad turn (ds_r = 0.1 + 0.3 b / 2); the gyro says 0.1 rad.
  const base::Pose2 wheels = IntegrateStep({}, 0.1 - 0.15 * kSeparation, 0.1 + 0.15 * kSeparation,
                                           kSeparation, Integration::kMidpoint);
  ekf.PredictWithGyro(wheels, 0.1, 0.04);
  EXPECT_NEAR(ekf.pose().x_m, 1.0 + 0.1 * std::cos(0.5 + 0.05), 1e-12);
  EXPECT_NEAR(ekf.pose().y_m, 2.0 + 0.1 * std::sin(0.5 + 0.05), 1e-12);
  EXPECT_NEAR(ekf.pose().yaw_rad, 0.6, 1e-12);
  // Yaw: the gyro's walk alone. Along the motion (at 0.55 rad): the mean of the two wheels'
  // variances k^2 |ds_w|, halved; across it, the heading's lever arm ds / 2.
  const Eigen::Matrix3d& p = ekf.covariance();
  const double yaw_var = 0.002 * 0.002 * 0.04;
  EXPECT_NEAR(p(2, 2), yaw_var, 1e-15);
  const double ds_var = 0.01 * (0.1 + 0.15 * kSeparation + 0.1 - 0.15 * kSeparation) / 4.0;
  const Eigen::Vector2d along(std::cos(0.55), std::sin(0.55));
  const Eigen::Vector2d across(-std::sin(0.55), std::cos(0.55));
  const Eigen::Matrix2d xy = p.topLeftCorner<2, 2>();
  EXPECT_NEAR(along.dot(xy * along), ds_var, 1e-12);
  EXPECT_NEAR(across.dot(xy * across), 0.05 * 0.05 * yaw_var, 1e-15);
  // Wheels spinning in place (a 1 rad turn the robot did not make): the gyro keeps the heading.
  PoseEkf spun(options, {}, Eigen::Matrix3d::Zero());
  spun.PredictWithGyro({0.0, 0.0, 1.0}, 0.0, 0.1);
  EXPECT_EQ(spun.pose(), (base::Pose2{0.0, 0.0, 0.0}));
}

// Ranges as upper bounds: a range longer than predicted (perhaps through a solid) changes
// nothing however long; a shorter one corrects as a two-sided one would, however short.
TEST(PoseEkfTest, AnUpperBoundRangeCorrectsOnlyWhenShorterThanPredicted) {
  PoseEkfOptions options;
  options.range_stddev_m = 0.05;
  options.ranges = RangeModel::kUpperBound;
  const Eigen::Matrix3d p = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  PoseEkf ekf(options, {1.0, 0.0, 0.0}, p);
  const Eigen::Vector2d anchor(4.0, 4.0);  // 5 m away
  for (const double longer : {5.001, 5.4, 50.0}) {
    EXPECT_FALSE(ekf.CorrectRange(anchor, longer).accepted) << longer;
    EXPECT_EQ(ekf.pose(), (base::Pose2{1.0, 0.0, 0.0}));
    EXPECT_EQ(ekf.covariance(), p);
  }
  // 0.4 m short: NIS 61, far beyond the two-sided gate, and used. The same update as a
  // two-sided filter without a gate makes.
  options.ranges = RangeModel::kTwoSided;
  options.range_gate_nis = 1e9;
  PoseEkf two_sided(options, {1.0, 0.0, 0.0}, p);
  const CorrectionResult shorter = ekf.CorrectRange(anchor, 4.6);
  EXPECT_TRUE(shorter.accepted);
  EXPECT_NEAR(shorter.nis, 0.16 / (1e-4 + 0.0025), 1e-9);
  two_sided.CorrectRange(anchor, 4.6);
  EXPECT_EQ(ekf.pose(), two_sided.pose());
  EXPECT_EQ(ekf.covariance(), two_sided.covariance());
  EXPECT_GT(ekf.pose().y_m, 0.0);  // towards the anchor
}

// A robot driving a figure of eight, its heading from a gyro of white noise: without any
// correction the filter's errors are as large as it says (NEES mean 3), though the wheels'
// heading would say otherwise.
TEST(PoseEkfTest, TheGyroPredictionIsConsistentByMonteCarlo) {
  PoseEkfOptions options;
  options.wheel_separation_m = kSeparation;
  options.wheel_noise_m_per_sqrt_m = 0.02;
  options.gyro_noise_rad_per_sqrt_s = 0.01;
  const double dt = 1.0 / 30.0;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  constexpr int kRuns = 400;
  constexpr int kSteps = 600;
  double nees_sum = 0.0;
  int count = 0;
  for (int run = 0; run < kRuns; ++run) {
    PoseEkf ekf(options, {}, Eigen::Matrix3d::Identity() * 1e-12);
    base::Pose2 truth, odometry;
    for (int k = 0; k < kSteps; ++k) {
      const double turn = (k / 300) % 2 == 0 ? 0.6 : -0.6;
      const double ds = 0.2 * dt;
      const double ds_r = ds + turn * dt * kSeparation / 2.0;
      const double ds_l = ds - turn * dt * kSeparation / 2.0;
      // Equal turns' wheel variances are close but not equal: each wheel errs by its own.
      const double e_r = 0.02 * std::sqrt(std::abs(ds_r)) * unit(rng);
      const double e_l = 0.02 * std::sqrt(std::abs(ds_l)) * unit(rng);
      const base::Pose2 next =
          IntegrateStep(odometry, ds_l, ds_r, kSeparation, Integration::kMidpoint);
      const base::Pose2 moved =
          IntegrateStep(truth, ds_l + e_l, ds_r + e_r, kSeparation, Integration::kMidpoint);
      // The gyro reads the true heading change plus its noise; the true heading change is the
      // wheels' own, but the filter's distance is theirs alone.
      const double true_dyaw = base::WrapAngle(moved.yaw_rad - truth.yaw_rad);
      const double gyro = true_dyaw + 0.01 * std::sqrt(dt) * unit(rng);
      ekf.PredictWithGyro(odometry.Inverse().Compose(next), gyro, dt);
      odometry = next;
      truth = moved;
      if (k % 30 == 29) {
        nees_sum += ekf.Nees(truth);
        ++count;
      }
    }
  }
  EXPECT_NEAR(nees_sum / count, 3.0, 0.25);
}

// A robot driving a figure of eight whose wheels err as the model says, ranged by four beacons
// with Gaussian noise: the filter's errors must be as large as it says they are.
TEST(PoseEkfTest, NeesAndNisAreConsistentByMonteCarlo) {
  PoseEkfOptions options;
  options.wheel_separation_m = kSeparation;
  options.wheel_noise_m_per_sqrt_m = 0.01;
  options.wheel_slip_fraction = 0.02;
  options.tick_m = 2.0 * std::numbers::pi * 0.033 / 4096;
  options.range_stddev_m = 0.05;
  options.range_gate_nis = 1e9;  // Gaussian ranges only: nothing to reject
  const std::vector<Eigen::Vector2d> anchors = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
  const double lower = ChiSquareQuantile(3, 0.025);
  const double upper = ChiSquareQuantile(3, 0.975);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  constexpr int kRuns = 400;
  constexpr int kSteps = 900;  // 30 s at 30 Hz, ranges at 10 Hz
  double nees_sum = 0.0, nis_sum = 0.0;
  int nees_count = 0, nis_count = 0, inside = 0;
  for (int run = 0; run < kRuns; ++run) {
    const Eigen::Matrix3d p0 = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
    base::Pose2 truth{unit(rng) * 0.01, unit(rng) * 0.01, unit(rng) * 0.01};
    PoseEkf ekf(options, {}, p0);
    base::Pose2 odometry;
    for (int k = 0; k < kSteps; ++k) {
      // Commanded wheel travels: 0.2 m/s with a turn that reverses every 10 s.
      const double turn = (k / 300) % 2 == 0 ? 0.6 : -0.6;
      const double ds = 0.2 / 30.0;
      const double ds_r = ds + turn / 30.0 * kSeparation / 2.0;
      const double ds_l = ds - turn / 30.0 * kSeparation / 2.0;
      // The true travels differ from the counted ones by the model's error.
      const auto err = [&](double travel) {
        const double variance =
            options.wheel_noise_m_per_sqrt_m * options.wheel_noise_m_per_sqrt_m * std::abs(travel) +
            std::pow(options.wheel_slip_fraction * travel, 2) +
            options.tick_m * options.tick_m / 6.0;
        return std::sqrt(variance) * unit(rng);
      };
      const base::Pose2 next =
          IntegrateStep(odometry, ds_l, ds_r, kSeparation, Integration::kMidpoint);
      ekf.Predict(odometry.Inverse().Compose(next));
      odometry = next;
      truth = IntegrateStep(truth, ds_l + err(ds_l), ds_r + err(ds_r), kSeparation,
                            Integration::kMidpoint);
      if (k % 3 == 2) {
        for (const Eigen::Vector2d& a : anchors) {
          const double range =
              (truth.translation() - a).norm() + options.range_stddev_m * unit(rng);
          const CorrectionResult r = ekf.CorrectRange(a, range);
          ASSERT_TRUE(r.accepted);
          nis_sum += r.nis;
          ++nis_count;
        }
      }
      const double nees = ekf.Nees(truth);
      nees_sum += nees;
      ++nees_count;
      inside += nees >= lower && nees <= upper;
    }
  }
  // The mean NEES of 3 dof is 3, the mean NIS of a range 1: each to within a few per cent of
  // 360,000 and 480,000 correlated samples.
  EXPECT_NEAR(nees_sum / nees_count, 3.0, 0.15);
  EXPECT_NEAR(nis_sum / nis_count, 1.0, 0.05);
  // And 95 % of the steps lie within the two-sided 95 % bounds.
  EXPECT_NEAR(static_cast<double>(inside) / nees_count, 0.95, 0.02);
}

}  // namespace
}  // namespace odolab::mapper

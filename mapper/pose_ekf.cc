#include "mapper/pose_ekf.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace odolab::mapper {

double ChiSquareQuantile(int dof, double p) {
  // Rows: dof 1, 2, 3; columns: p = 0.005, 0.025, 0.95, 0.975, 0.99, 0.995.
  static constexpr double kP[6] = {0.005, 0.025, 0.95, 0.975, 0.99, 0.995};
  static constexpr double kQ[3][6] = {
      {3.927e-5, 9.821e-4, 3.841459, 5.023886, 6.634897, 7.879439},
      {0.010025, 0.050636, 5.991465, 7.377759, 9.210340, 10.596635},
      {0.071722, 0.215795, 7.814728, 9.348404, 11.344867, 12.838156},
  };
  if (dof >= 1 && dof <= 3) {
    for (int i = 0; i < 6; ++i) {
      if (std::abs(p - kP[i]) < 1e-12) return kQ[dof - 1][i];
    }
  }
  throw std::invalid_argument("no chi-square quantile for " + std::to_string(dof) +
                              " degrees of freedom at p = " + std::to_string(p));
}

PoseEkf::PoseEkf(const PoseEkfOptions& options, const base::Pose2& pose,
                 const Eigen::Matrix3d& covariance)
    : options_(options), pose_(pose), covariance_(covariance) {}

Eigen::Matrix3d PoseEkf::IncrementCovariance(const base::Pose2& increment) const {
  const double b = options_.wheel_separation_m;
  const double dyaw = increment.yaw_rad;
  const double ds = std::copysign(std::hypot(increment.x_m, increment.y_m), increment.x_m);
  const double ds_r = ds + dyaw * b / 2.0;
  const double ds_l = ds - dyaw * b / 2.0;
  const Eigen::Matrix2d wheels =
      Eigen::Vector2d(WheelVariance(ds_r), WheelVariance(ds_l)).asDiagonal();
  // (ds, dyaw) from (ds_r, ds_l).
  Eigen::Matrix2d to_motion;
  to_motion << 0.5, 0.5, 1.0 / b, -1.0 / b;
  // The body-frame increment (midpoint rule) from (ds, dyaw): dx = ds cos(dyaw / 2),
  // dy = ds sin(dyaw / 2), yaw = dyaw.
  const double c = std::cos(dyaw / 2.0);
  const double s = std::sin(dyaw / 2.0);
  Eigen::Matrix<double, 3, 2> to_increment;
  to_increment << c, -ds * s / 2.0, s, ds * c / 2.0, 0.0, 1.0;
  const Eigen::Matrix<double, 3, 2> j = to_increment * to_motion;
  return j * wheels * j.transpose();
}

double PoseEkf::WheelVariance(double travel_m) const {
  const double k = options_.wheel_noise_m_per_sqrt_m;
  const double f = options_.wheel_slip_fraction;
  const double q = options_.tick_m;
  return k * k * std::abs(travel_m) + f * f * travel_m * travel_m + q * q / 6.0;
}

void PoseEkf::Predict(const base::Pose2& increment) {
  Move(increment, IncrementCovariance(increment));
}

void PoseEkf::PredictWithGyro(const base::Pose2& increment, double gyro_yaw_rad, double dt_s) {
  const double b = options_.wheel_separation_m;
  const double ds = std::copysign(std::hypot(increment.x_m, increment.y_m), increment.x_m);
  const double ds_r = ds + increment.yaw_rad * b / 2.0;
  const double ds_l = ds - increment.yaw_rad * b / 2.0;
  // ds = (ds_r + ds_l) / 2 of independent wheels; the heading's walk from the gyro.
  const double g = options_.gyro_noise_rad_per_sqrt_s;
  const double ds_variance = (WheelVariance(ds_r) + WheelVariance(ds_l)) / 4.0;
  const Eigen::Matrix2d motion = Eigen::Vector2d(ds_variance, g * g * dt_s).asDiagonal();
  // The body-frame increment (midpoint rule) from (ds, dyaw), as in IncrementCovariance.
  const double c = std::cos(gyro_yaw_rad / 2.0);
  const double s = std::sin(gyro_yaw_rad / 2.0);
  Eigen::Matrix<double, 3, 2> j;
  j << c, -ds * s / 2.0, s, ds * c / 2.0, 0.0, 1.0;
  Move({ds * c, ds * s, gyro_yaw_rad}, j * motion * j.transpose());
}

void PoseEkf::Move(const base::Pose2& increment, const Eigen::Matrix3d& noise) {
  const double c = std::cos(pose_.yaw_rad);
  const double s = std::sin(pose_.yaw_rad);
  // x' = x + R(yaw) d, yaw' = yaw + dyaw: the Jacobians in the state and in the increment.
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * increment.x_m - c * increment.y_m;
  f(1, 2) = c * increment.x_m - s * increment.y_m;
  Eigen::Matrix3d rotate = Eigen::Matrix3d::Identity();
  rotate.topLeftCorner<2, 2>() << c, -s, s, c;
  covariance_ = f * covariance_ * f.transpose() + rotate * noise * rotate.transpose();
  pose_ = pose_.Compose(increment);
}

template <int kRows>
void PoseEkf::Apply(const Eigen::Matrix<double, kRows, 1>& nu,
                    const Eigen::Matrix<double, kRows, 3>& h,
                    const Eigen::Matrix<double, kRows, kRows>& r) {
  const Eigen::Matrix<double, kRows, kRows> innovation = h * covariance_ * h.transpose() + r;
  const Eigen::Matrix<double, 3, kRows> gain = covariance_ * h.transpose() * innovation.inverse();
  const Eigen::Vector3d dx = gain * nu;
  pose_.x_m += dx.x();
  pose_.y_m += dx.y();
  pose_.yaw_rad = base::WrapAngle(pose_.yaw_rad + dx.z());
  const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - gain * h;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + gain * r * gain.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
}

CorrectionResult PoseEkf::CorrectRange(const Eigen::Vector2d& anchor, double range_m) {
  const Eigen::Vector2d d = pose_.translation() - anchor;
  const double predicted = d.norm();
  CorrectionResult result;
  if (!(predicted > 1e-9)) return result;  // at the anchor: no direction to correct along
  Eigen::Matrix<double, 1, 3> h;
  h << d.x() / predicted, d.y() / predicted, 0.0;
  const double variance = options_.range_stddev_m * options_.range_stddev_m;
  const double innovation = range_m - predicted;
  const double s = (h * covariance_ * h.transpose())(0, 0) + variance;
  result.nis = innovation * innovation / s;
  if (options_.ranges == RangeModel::kUpperBound) {
    // Only a range shorter than predicted says something (a longer one may be non-line-of-sight).
    if (innovation > 0.0) return result;
  } else if (!(result.nis <= options_.range_gate_nis)) {
    return result;
  }
  Apply<1>(Eigen::Matrix<double, 1, 1>(innovation), h, Eigen::Matrix<double, 1, 1>(variance));
  result.accepted = true;
  return result;
}

CorrectionResult PoseEkf::CorrectPose(const base::Pose2& z, const Eigen::Matrix3d& r) {
  const Eigen::Vector3d nu(z.x_m - pose_.x_m, z.y_m - pose_.y_m,
                           base::WrapAngle(z.yaw_rad - pose_.yaw_rad));
  CorrectionResult result;
  result.nis = nu.dot((covariance_ + r).inverse() * nu);
  Apply<3>(nu, Eigen::Matrix3d::Identity(), r);
  result.accepted = true;
  return result;
}

double PoseEkf::Nees(const base::Pose2& truth) const {
  const Eigen::Vector3d e(pose_.x_m - truth.x_m, pose_.y_m - truth.y_m,
                          base::WrapAngle(pose_.yaw_rad - truth.yaw_rad));
  return e.dot(covariance_.inverse() * e);
}

}  // namespace odolab::mapper

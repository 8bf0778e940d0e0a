// PoseEkf: an extended Kalman filter of the planar pose (x, y, yaw) that fuses wheel odometry (the
// prediction) with ranges to beacons at known positions (UWB indoor positioning) and with pose
// fixes (a scan match), as in Thrun, Burgard & Fox, "Probabilistic Robotics", ch. 3 and 7.
//
// Prediction: each odometry increment (the relative motion the odometry integrated over one
// encoder step, in the body frame at its start) moves the mean exactly as the odometry did; its
// covariance comes from the wheels (Siegwart, Nourbakhsh & Scaramuzza, "Introduction to
// Autonomous Mobile Robots", 2nd ed., sec. 5.2.4): the increment is read back as the two wheels'
// travels ds_r = ds + dyaw b / 2, ds_l = ds - dyaw b / 2, and each wheel's error is independent
// with variance
//   k^2 |ds_w|  +  (f ds_w)^2  +  q^2 / 6
// k: a random walk (slip that averages out, per sqrt(metre)); f: slip in proportion to the
// travel (the part of a step's slip that does not average out within it); q: one encoder tick of
// travel (each step's count is off by the difference of two uniform quantization errors). The
// wheel variances reach the pose through the midpoint rule's Jacobians.
//
// Range correction: z = |p - a| + v, v ~ N(0, sigma^2), in one of two models:
//   two-sided     a chi-square gate on the normalized innovation squared (NIS): a range whose
//                 NIS exceeds the gate is rejected, as non-line-of-sight ranges (biased long) are
//   upper bound   a range is read as a bound: the distance is at most z (a non-line-of-sight
//                 range is long, never short). It corrects only when it is shorter than predicted
//                 (the bound is violated), as a measurement of variance sigma^2, and is ignored
//                 otherwise: the active-set treatment of an inequality constraint (Simon,
//                 "Kalman filtering with state constraints: a survey of linear and nonlinear
//                 algorithms", IET Control Theory & Applications 4(8), 2010). It gives up half
//                 of the line-of-sight ranges' information for immunity to the long ones.
// Updates use the Joseph form, so the covariance stays symmetric and positive definite.
//
// Heading from a gyro (PredictWithGyro): the increment's heading change is the gyro's, its
// distance the wheels', as the TurtleBot3 firmware's odometry takes its heading from the IMU.
#ifndef ODOLAB_MAPPER_POSE_EKF_H_
#define ODOLAB_MAPPER_POSE_EKF_H_

#include <Eigen/Core>

#include "mapper/base/pose2.h"

namespace odolab::mapper {

enum class RangeModel { kTwoSided, kUpperBound };

struct PoseEkfOptions {
  double wheel_separation_m = 0.287;      // b: the robot software's nominal separation
  double wheel_noise_m_per_sqrt_m = 0.0;  // k
  double wheel_slip_fraction = 0.0;       // f
  double tick_m = 0.0;                    // q: wheel travel of one encoder tick
  double range_stddev_m = 0.05;           // sigma of a beacon range
  double range_gate_nis = 6.635;          // chi-square(1) at 99 %: reject a range beyond it
  RangeModel ranges = RangeModel::kTwoSided;
  // The heading's random walk when a gyro gives it (PredictWithGyro), rad per sqrt(s): the
  // gyro's white noise and what its bias adds over the run.
  double gyro_noise_rad_per_sqrt_s = 0.0;
};

// The chi-square quantile of 'dof' (1, 2 or 3) degrees of freedom at probability 'p' (0.005,
// 0.025, 0.95, 0.975, 0.99 or 0.995), from the standard tables; throws std::invalid_argument
// for any other.
double ChiSquareQuantile(int dof, double p);

// What one correction did.
struct CorrectionResult {
  double nis = 0.0;  // normalized innovation squared
  bool accepted = false;
};

class PoseEkf {
 public:
  // Starts at 'pose' with covariance 'covariance' (yaw in radians).
  PoseEkf(const PoseEkfOptions& options, const base::Pose2& pose,
          const Eigen::Matrix3d& covariance);

  // Moves the estimate by 'increment' (the odometry's motion over one step, in the body frame
  // at its start) and grows the covariance by the wheels' noise.
  void Predict(const base::Pose2& increment);
  // The same with the heading from a gyro ("gyrodometry", as the TurtleBot3 firmware's odometry
  // takes it from the IMU): the increment's distance is the wheels', its heading change
  // 'gyro_yaw_rad' (the gyro's integral over the same 'dt_s'), the distance's variance from the
  // wheels' model and the heading's gyro_noise^2 dt_s, independent.
  void PredictWithGyro(const base::Pose2& increment, double gyro_yaw_rad, double dt_s);
  // Corrects with the range 'range_m' measured to an anchor at 'anchor' (map frame), unless
  // the innovation fails the gate (two-sided) or is positive (upper bound).
  CorrectionResult CorrectRange(const Eigen::Vector2d& anchor, double range_m);
  // Corrects with a measurement 'z' of the whole pose with covariance 'r' (no gate).
  CorrectionResult CorrectPose(const base::Pose2& z, const Eigen::Matrix3d& r);

  const base::Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  // The process noise one Predict of 'increment' adds (before the Jacobian of the state):
  // exposed for tests.
  Eigen::Matrix3d IncrementCovariance(const base::Pose2& increment) const;

  // The normalized estimation error squared of the estimate against 'truth' (yaw wrapped).
  double Nees(const base::Pose2& truth) const;

 private:
  // Moves the mean by 'increment' and adds its covariance 'noise' (body frame).
  void Move(const base::Pose2& increment, const Eigen::Matrix3d& noise);
  // A wheel's travel variance (see the header comment).
  double WheelVariance(double travel_m) const;
  // Applies the correction of innovation 'nu' with measurement Jacobian 'h' and noise 'r'.
  template <int kRows>
  void Apply(const Eigen::Matrix<double, kRows, 1>& nu, const Eigen::Matrix<double, kRows, 3>& h,
             const Eigen::Matrix<double, kRows, kRows>& r);

  PoseEkfOptions options_;
  base::Pose2 pose_;
  Eigen::Matrix3d covariance_;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_POSE_EKF_H_

// Wheel odometry: encoder ticks to a planar pose estimate, with the robot software's nominal
// wheel radius and separation (which may differ from the truth: that is what calibration finds).
//
// Integration of one step in which the wheels travel ds_l and ds_r (ds = (ds_r + ds_l) / 2,
// dtheta = (ds_r - ds_l) / b):
//   kEuler     x += ds cos(theta)                  (heading at the start of the step)
//   kMidpoint  x += ds cos(theta + dtheta / 2)     (second-order; the TurtleBot3 firmware, RK2)
//   kExactArc  x += ds sin(dtheta) / dtheta ...    (the circular arc, as ROS diff_drive_controller)
// On a constant-curvature path the position error per unit distance is about dtheta / 2 for
// Euler, dtheta^2 / 24 for the midpoint rule, and 0 for the exact arc.
#ifndef ODOLAB_MAPPER_ODOMETRY_H_
#define ODOLAB_MAPPER_ODOMETRY_H_

#include <cstdint>
#include <optional>
#include <string_view>

#include "mapper/base/messages.h"

namespace odolab::mapper {

enum class Integration { kEuler, kMidpoint, kExactArc };

// Returns the integration named 'name' ("euler", "midpoint" or "exact_arc"), or nullopt.
std::optional<Integration> ParseIntegration(std::string_view name);
// Returns the name of 'integration' as ParseIntegration reads it.
const char* IntegrationName(Integration integration);

struct OdometryOptions {
  double wheel_radius_left_m = 0.033;  // nominal (TurtleBot3 WHEEL_RADIUS)
  double wheel_radius_right_m = 0.033;
  double wheel_separation_m = 0.287;  // nominal (Waffle Pi WHEEL_SEPARATION)
  int ticks_per_rev = 4096;
  Integration integration = Integration::kMidpoint;
};

// Returns the signed number of ticks from 'from' to 'to' of an int32 counter that may have
// wrapped around once in between (the shorter way round).
inline std::int64_t TickDelta(std::int32_t from, std::int32_t to) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(to) -
                                   static_cast<std::uint32_t>(from));
}

// Returns 'pose' advanced by a step in which the left and right wheels roll ds_left_m and
// ds_right_m on wheels 'separation_m' apart.
base::Pose2 IntegrateStep(const base::Pose2& pose, double ds_left_m, double ds_right_m,
                          double separation_m, Integration integration);

// Dead reckoning from a stream of EncoderSample: the first sample sets the baseline.
class Odometry {
 public:
  explicit Odometry(const OdometryOptions& options, const base::Pose2& start = {});

  // Folds in one sample; returns the pose after it.
  const base::Pose2& Update(const base::EncoderSample& sample);
  // Starts again from 'pose' at the next sample (the baseline is kept).
  void ResetPose(const base::Pose2& pose) { pose_ = pose; }

  const base::Pose2& pose() const { return pose_; }
  // Ticks counted since the first sample, unwrapped (64-bit).
  std::int64_t left_ticks() const { return left_total_; }
  std::int64_t right_ticks() const { return right_total_; }
  // Wheel angles turned since the first sample, radians.
  double left_angle_rad() const;
  double right_angle_rad() const;
  const OdometryOptions& options() const { return options_; }

 private:
  OdometryOptions options_;
  base::Pose2 pose_;
  bool has_baseline_ = false;
  base::EncoderSample last_;
  std::int64_t left_total_ = 0;
  std::int64_t right_total_ = 0;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_ODOMETRY_H_

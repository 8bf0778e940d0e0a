#include "mapper/odometry.h"

#include <cmath>
#include <numbers>

namespace odolab::mapper {

std::optional<Integration> ParseIntegration(std::string_view name) {
  for (const Integration i :
       {Integration::kEuler, Integration::kMidpoint, Integration::kExactArc}) {
    if (name == IntegrationName(i)) return i;
  }
  return std::nullopt;
}

const char* IntegrationName(Integration integration) {
  switch (integration) {
    case Integration::kEuler:
      return "euler";
    case Integration::kMidpoint:
      return "midpoint";
    case Integration::kExactArc:
      return "exact_arc";
  }
  return "";
}

base::Pose2 IntegrateStep(const base::Pose2& pose, double ds_left_m, double ds_right_m,
                          double separation_m, Integration integration) {
  const double ds = 0.5 * (ds_right_m + ds_left_m);
  const double dtheta = (ds_right_m - ds_left_m) / separation_m;
  double dx = 0.0;
  double dy = 0.0;
  switch (integration) {
    case Integration::kEuler:
      dx = ds * std::cos(pose.yaw_rad);
      dy = ds * std::sin(pose.yaw_rad);
      break;
    case Integration::kMidpoint:
      dx = ds * std::cos(pose.yaw_rad + 0.5 * dtheta);
      dy = ds * std::sin(pose.yaw_rad + 0.5 * dtheta);
      break;
    case Integration::kExactArc:
      // Chord of the arc: length 2 R sin(dtheta / 2) = ds sinc(dtheta / 2), at the mid heading.
      // The series keeps it exact as dtheta -> 0 (straight line).
      {
        const double half = 0.5 * dtheta;
        const double sinc = std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
        dx = ds * sinc * std::cos(pose.yaw_rad + half);
        dy = ds * sinc * std::sin(pose.yaw_rad + half);
      }
      break;
  }
  return {pose.x_m + dx, pose.y_m + dy, base::WrapAngle(pose.yaw_rad + dtheta)};
}

Odometry::Odometry(const OdometryOptions& options, const base::Pose2& start)
    : options_(options), pose_(start) {}

const base::Pose2& Odometry::Update(const base::EncoderSample& sample) {
  if (!has_baseline_) {
    has_baseline_ = true;
    last_ = sample;
    return pose_;
  }
  const std::int64_t dl = TickDelta(last_.left_ticks, sample.left_ticks);
  const std::int64_t dr = TickDelta(last_.right_ticks, sample.right_ticks);
  last_ = sample;
  left_total_ += dl;
  right_total_ += dr;
  const double left_per_tick =
      2.0 * std::numbers::pi * options_.wheel_radius_left_m / options_.ticks_per_rev;
  const double right_per_tick =
      2.0 * std::numbers::pi * options_.wheel_radius_right_m / options_.ticks_per_rev;
  pose_ = IntegrateStep(pose_, dl * left_per_tick, dr * right_per_tick, options_.wheel_separation_m,
                        options_.integration);
  return pose_;
}

double Odometry::left_angle_rad() const {
  return 2.0 * std::numbers::pi * static_cast<double>(left_total_) / options_.ticks_per_rev;
}

double Odometry::right_angle_rad() const {
  return 2.0 * std::numbers::pi * static_cast<double>(right_total_) / options_.ticks_per_rev;
}

}  // namespace odolab::mapper

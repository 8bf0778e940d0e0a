#include "sim/lidar.h"

#include <algorithm>
#include <cmath>

namespace odolab::sim {

Lidar::Lidar(const LidarSpec& spec, const RayCaster& caster) : spec_(spec), caster_(caster) {
  // Beam directions in base_link axes: the mount's yaw is folded in once.
  local_dirs_.reserve(spec_.beams);
  for (int i = 0; i < spec_.beams; ++i) {
    const double angle = spec_.mount.yaw_rad + spec_.angle_min + i * spec_.angle_increment();
    local_dirs_.emplace_back(std::cos(angle), std::sin(angle));
  }
}

Vec2 Lidar::BeamDirection(int beam, const Vec2& yaw) const {
  const Vec2& local = local_dirs_[beam];
  return {yaw.x() * local.x() - yaw.y() * local.y(), yaw.y() * local.x() + yaw.x() * local.y()};
}

base::Pose2 Lidar::SensorPose(const base::Pose2& base_pose) const {
  return base_pose.Compose(spec_.mount);
}

double Lidar::TrueRange(int beam, const base::Pose2& base_pose) const {
  return TrueRange(beam, base_pose, Vec2(std::cos(base_pose.yaw_rad), std::sin(base_pose.yaw_rad)));
}

double Lidar::TrueRange(int beam, const base::Pose2& base_pose, const Vec2& yaw) const {
  // base_pose.Apply(mount), with the cosine and sine already taken (the same sums in the same
  // order, so the same bits).
  const Vec2& m = spec_.mount.translation();
  const Vec2 origin(base_pose.x_m + yaw.x() * m.x() - yaw.y() * m.y(),
                    base_pose.y_m + yaw.y() * m.x() + yaw.x() * m.y());
  return caster_.CastUnlessInside(origin, BeamDirection(beam, yaw), spec_.range_max);
}

inline float Lidar::Report(double true_range_m, Rng& rng) const {
  const double noise = spec_.noise == RangeNoise::kNone ? 0.0 : rng.Normal();
  if (std::isinf(true_range_m)) {
    return spec_.no_return == NoReturn::kInfinity ? std::numeric_limits<float>::infinity() : 0.0f;
  }
  if (true_range_m < spec_.range_min) return 0.0f;
  const double noisy = true_range_m + noise * NoiseStddev(true_range_m);
  return static_cast<float>(std::clamp(noisy, spec_.range_min, spec_.range_max));
}

float Lidar::MeasureBeam(int beam, const base::Pose2& base_pose, Rng& rng) const {
  return Report(TrueRange(beam, base_pose), rng);
}

float Lidar::MeasureBeam(int beam, const base::Pose2& base_pose, const Vec2& heading,
                         Rng& rng) const {
  return Report(TrueRange(beam, base_pose, heading), rng);
}

base::LaserScan Lidar::EmptyScan(double stamp_s) const {
  base::LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.angle_min_rad = spec_.angle_min;
  scan.angle_increment_rad = spec_.angle_increment();
  scan.time_increment_s = spec_.time_increment();
  scan.scan_time_s = 1.0 / spec_.rate_hz;
  scan.range_min_m = spec_.range_min;
  scan.range_max_m = spec_.range_max;
  return scan;
}

base::LaserScan Lidar::Scan(const base::Pose2& base_pose, double stamp_s, Rng& rng) const {
  base::LaserScan scan = EmptyScan(stamp_s);
  scan.ranges_m.resize(spec_.beams);
  const base::Pose2 sensor = SensorPose(base_pose);
  const Vec2 origin(sensor.x_m, sensor.y_m);
  ranges_.assign(spec_.beams, 0.0);
  if (!caster_.IsInsideSolid(origin)) {
    const Vec2 yaw(std::cos(base_pose.yaw_rad), std::sin(base_pose.yaw_rad));
    world_dirs_.resize(spec_.beams);
    for (int i = 0; i < spec_.beams; ++i) world_dirs_[i] = BeamDirection(i, yaw);
    caster_.CastFan(origin, sensor.yaw_rad + spec_.angle_min, spec_.angle_increment(), world_dirs_,
                    spec_.range_max, ranges_, fan_scratch_);
  }
  for (int i = 0; i < spec_.beams; ++i) scan.ranges_m[i] = Report(ranges_[i], rng);
  return scan;
}

}  // namespace odolab::sim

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

base::Pose2 Lidar::SensorPose(const base::Pose2& base_pose) const {
  return base_pose.Compose(spec_.mount);
}

double Lidar::TrueRange(int beam, const base::Pose2& base_pose) const {
  return TrueRange(beam, base_pose, Vec2(std::cos(base_pose.yaw_rad), std::sin(base_pose.yaw_rad)));
}

float Lidar::MeasureBeam(int beam, const base::Pose2& base_pose, Rng& rng) const {
  return Report(TrueRange(beam, base_pose), rng);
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

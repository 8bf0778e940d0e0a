#include "sim/lidar_sensor.h"

#include <cmath>
#include <utility>

namespace odolab::sim {

LidarSensor::LidarSensor(const Model& model, std::uint64_t seed)
    : lidar_(model.robot.lidar, *model.ray_caster), rng_(seed, "lidar") {
  filling_ = lidar_.EmptyScan(0.0);
  filling_.ranges_m.assign(model.robot.lidar.beams, 0.0f);
  completed_ = filling_;
}

void LidarSensor::Step(const StepMotion& motion, StepEvents& events) {
  const int beams = lidar_.spec().beams;
  const double time_increment = lidar_.spec().time_increment();
  const double t0 = motion.t0_s;
  const double t1 = motion.t1_s;
  const base::Pose2& a = motion.pose0;
  const base::Pose2& b = motion.pose1;
  // base::Interpolate's sums (the same bits), its turn wrapped once per step.
  const double turn = base::WrapAngle(b.yaw_rad - a.yaw_rad);
  // The heading's cosine and sine once per step; each beam's turned from them (the step turns a
  // few milliradians at most), unless the step turned more than kSmallTurnRad.
  Vec2 heading0(0.0, 0.0);
  for (;; ++next_beam_) {
    const double fire_time = static_cast<double>(next_beam_) * time_increment;
    if (fire_time >= t1) break;
    // The step's own heading, continuous (not wrapped), as the chassis integrates it.
    const double f = (fire_time - t0) / (t1 - t0);
    const base::Pose2 pose_then = {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m),
                                   a.yaw_rad + f * turn};
    Vec2 heading;
    if (std::abs(f * turn) <= kSmallTurnRad) {
      if (heading0.x() == 0.0 && heading0.y() == 0.0) {
        heading0 = Vec2(std::cos(a.yaw_rad), std::sin(a.yaw_rad));
      }
      heading = TurnBySmallAngle(heading0, f * turn);
    } else {
      heading = Vec2(std::cos(pose_then.yaw_rad), std::sin(pose_then.yaw_rad));
    }
    const int beam = static_cast<int>(next_beam_ % beams);
    if (beam == 0) {
      filling_.stamp_s = fire_time;
      filling_start_pose_ = {pose_then.x_m, pose_then.y_m, base::WrapAngle(pose_then.yaw_rad)};
    }
    filling_.ranges_m[beam] = lidar_.MeasureBeam(beam, pose_then, heading, rng_);
    if (beam == beams - 1) {
      std::swap(filling_, completed_);
      revolution_ = {&completed_, filling_start_pose_};
      events.Put(revolution_);
    }
  }
}

}  // namespace odolab::sim

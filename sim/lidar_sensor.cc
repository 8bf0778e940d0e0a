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
  // The heading's cosine and sine once per step; each beam's are turned from them by the part
  // of the step's turn done when it fires (a few milliradians at most), unless that exceeds
  // kSmallTurnRad. The turn is Interpolate's, so the beam's heading angle is the pose's.
  const double turn = base::WrapAngle(motion.pose1.yaw_rad - motion.pose0.yaw_rad);
  const Vec2 heading0(std::cos(motion.pose0.yaw_rad), std::sin(motion.pose0.yaw_rad));
  // base::Interpolate(pose0, pose1, f, /*wrap=*/false) with its differences taken once.
  const base::Pose2& a = motion.pose0;
  const double move_x = motion.pose1.x_m - a.x_m;
  const double move_y = motion.pose1.y_m - a.y_m;
  for (;; ++next_beam_, beam_ = beam_ + 1 == beams ? 0 : beam_ + 1) {
    const double fire_time = static_cast<double>(next_beam_) * time_increment;
    if (fire_time >= t1) break;
    const double f = (fire_time - t0) / (t1 - t0);
    // The step's own heading, continuous (not wrapped), as the chassis integrates it.
    const base::Pose2 pose_then{a.x_m + f * move_x, a.y_m + f * move_y, a.yaw_rad + f * turn};
    const Vec2 heading = std::abs(f * turn) <= kSmallTurnRad
                             ? TurnBySmallAngle(heading0, f * turn)
                             : Vec2(std::cos(pose_then.yaw_rad), std::sin(pose_then.yaw_rad));
    const int beam = beam_;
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

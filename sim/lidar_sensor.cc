#include "sim/lidar_sensor.h"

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
  for (;; ++next_beam_) {
    const double fire_time = static_cast<double>(next_beam_) * time_increment;
    if (fire_time >= t1) break;
    // The step's own heading, continuous (not wrapped), as the chassis integrates it.
    const base::Pose2 pose_then =
        base::Interpolate(motion.pose0, motion.pose1, (fire_time - t0) / (t1 - t0),
                          /*wrap=*/false);
    const int beam = static_cast<int>(next_beam_ % beams);
    if (beam == 0) {
      filling_.stamp_s = fire_time;
      filling_start_pose_ = {pose_then.x_m, pose_then.y_m, base::WrapAngle(pose_then.yaw_rad)};
    }
    filling_.ranges_m[beam] = lidar_.MeasureBeam(beam, pose_then, rng_);
    if (beam == beams - 1) {
      std::swap(filling_, completed_);
      revolution_ = {&completed_, filling_start_pose_};
      events.Put(revolution_);
    }
  }
}

}  // namespace odolab::sim

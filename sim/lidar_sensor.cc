#include "sim/lidar_sensor.h"

#include <array>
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
  // The beams due in this step, a chunk at a time: their poses first, then their casts two by
  // two (Lidar::TrueRanges), then their reports and noise in firing order.
  constexpr int kChunk = 16;
  std::array<double, kChunk> fire_times;
  std::array<base::Pose2, kChunk> poses;
  std::array<Vec2, kChunk> headings;
  std::array<int, kChunk> beam_of;
  std::array<double, kChunk> ranges;
  for (bool more = true; more;) {
    int n = 0;
    for (int beam = beam_; n < kChunk; ++n, beam = beam + 1 == beams ? 0 : beam + 1) {
      const double fire_time = static_cast<double>(next_beam_ + n) * time_increment;
      if (fire_time >= t1) break;
      const double f = (fire_time - t0) / (t1 - t0);
      // The step's own heading, continuous (not wrapped), as the chassis integrates it.
      poses[n] = {a.x_m + f * move_x, a.y_m + f * move_y, a.yaw_rad + f * turn};
      headings[n] = std::abs(f * turn) <= kSmallTurnRad
                        ? TurnBySmallAngle(heading0, f * turn)
                        : Vec2(std::cos(poses[n].yaw_rad), std::sin(poses[n].yaw_rad));
      fire_times[n] = fire_time;
      beam_of[n] = beam;
    }
    more = n == kChunk;
    int i = 0;
    for (; i + 1 < n; i += 2) {
      std::array<double, 2> pair;
      lidar_.TrueRanges({beam_of[i], beam_of[i + 1]}, {poses[i], poses[i + 1]},
                        {headings[i], headings[i + 1]}, pair);
      ranges[i] = pair[0];
      ranges[i + 1] = pair[1];
    }
    if (i < n) ranges[i] = lidar_.TrueRange(beam_of[i], poses[i], headings[i]);
    for (i = 0; i < n; ++i, ++next_beam_, beam_ = beam_ + 1 == beams ? 0 : beam_ + 1) {
      if (beam_ == 0) {
        filling_.stamp_s = fire_times[i];
        filling_start_pose_ = {poses[i].x_m, poses[i].y_m, base::WrapAngle(poses[i].yaw_rad)};
      }
      filling_.ranges_m[beam_] = lidar_.Report(ranges[i], rng_);
      if (beam_ == beams - 1) {
        std::swap(filling_, completed_);
        revolution_ = {&completed_, filling_start_pose_};
        events.Put(revolution_);
      }
    }
  }
}

}  // namespace odolab::sim

#include "sim/lidar_sensor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "sim/lane_pair.h"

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
  // The beams due in this step, a chunk at a time: their poses two by two (the two lanes of a
  // Pair doing each beam's scalar arithmetic), then their casts two by two (Lidar::TrueRanges),
  // then their reports and noise one by one in firing order.
  constexpr int kChunk = 16;
  double fire_times[kChunk], xs[kChunk], ys[kChunk], yaws[kChunk], cosines[kChunk], sines[kChunk];
  double ranges[kChunk];
  int beam_of[kChunk];
  for (bool more = true; more;) {
    int n = 0;
    for (int beam = beam_; n < kChunk; ++n, beam = beam + 1 == beams ? 0 : beam + 1) {
      fire_times[n] = static_cast<double>(next_beam_ + n) * time_increment;
      if (fire_times[n] >= t1) break;
      beam_of[n] = beam;
    }
    more = n == kChunk;
    for (int i = 0; i < n; i += 2) {
      const int j = std::min(i + 1, n - 1);  // an odd last beam fills both lanes
      const Pair f = (Pair{fire_times[i], fire_times[j]} - t0) / (t1 - t0);
      // The step's own heading, continuous (not wrapped), as the chassis integrates it.
      const Pair x = a.x_m + f * move_x;
      const Pair y = a.y_m + f * move_y;
      const Pair d = f * turn;
      const Pair yaw = a.yaw_rad + d;
      Pair cos_d, sin_d;
      SmallTurnCosSin(d, cos_d, sin_d);
      const Pair c = heading0.x() * cos_d - heading0.y() * sin_d;
      const Pair s = heading0.y() * cos_d + heading0.x() * sin_d;
      for (int lane = 0; lane < 2; ++lane) {
        const int k = i + lane;
        xs[k] = x[lane];
        ys[k] = y[lane];
        yaws[k] = yaw[lane];
        const bool small = std::abs(d[lane]) <= kSmallTurnRad;
        cosines[k] = small ? c[lane] : std::cos(yaw[lane]);
        sines[k] = small ? s[lane] : std::sin(yaw[lane]);
      }
    }
    int i = 0;
    for (; i + 1 < n; i += 2) {
      std::array<double, 2> pair;
      lidar_.TrueRanges({beam_of[i], beam_of[i + 1]},
                        {base::Pose2{xs[i], ys[i], yaws[i]}, {xs[i + 1], ys[i + 1], yaws[i + 1]}},
                        {Vec2(cosines[i], sines[i]), Vec2(cosines[i + 1], sines[i + 1])}, pair);
      ranges[i] = pair[0];
      ranges[i + 1] = pair[1];
    }
    if (i < n) {
      ranges[i] = lidar_.TrueRange(beam_of[i], {xs[i], ys[i], yaws[i]}, Vec2(cosines[i], sines[i]));
    }
    for (i = 0; i < n; ++i, ++next_beam_, beam_ = beam_ + 1 == beams ? 0 : beam_ + 1) {
      if (beam_ == 0) {
        filling_.stamp_s = fire_times[i];
        filling_start_pose_ = {xs[i], ys[i], base::WrapAngle(yaws[i])};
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

// Lidar: an LDS-01-style rotating range sensor cast against a world's static solids.
//
// Beam i points at angle_min + i * angle_increment in base_scan (counter-clockwise) and fires at
// i * time_increment after the scan starts, so a simulator can place each beam at the pose the
// robot has when it fires (a moving robot gets a skewed scan, as a real one does).
//
// Per beam, with r the exact distance to the first surface along the beam:
//   r > range_max (nothing within range)  -> the no-return value: +inf, or 0.0 (real driver)
//   r < range_min, or the sensor origin lies inside a solid -> 0.0 ("too close", as the real
//        LDS-01 reports any reading it cannot make; every consumer treats it as invalid)
//   otherwise -> r plus noise, clamped to [range_min, range_max] (as Gazebo's ray sensor does)
// Exactly one normal variate is drawn per beam whenever noise is on, so the noise stream never
// depends on what the beams hit.
//
// A Lidar keeps scratch space for its ray casts: use one per thread.
#ifndef ODOLAB_SIM_LIDAR_H_
#define ODOLAB_SIM_LIDAR_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "mapper/base/messages.h"
#include "sim/ray_caster.h"
#include "sim/rng.h"
#include "sim/robot_spec.h"

namespace odolab::sim {

class Lidar {
 public:
  // 'caster' must outlive the Lidar.
  Lidar(const LidarSpec& spec, const RayCaster& caster);

  // Returns the pose of base_scan in the world for the base_link pose 'base_pose'.
  base::Pose2 SensorPose(const base::Pose2& base_pose) const;

  // Returns the exact distance (no noise) along beam 'beam' of the sensor on a robot whose
  // base_link is at 'base_pose': +inf beyond range_max, 0.0 if the sensor is inside a solid.
  double TrueRange(int beam, const base::Pose2& base_pose) const;
  // The same with the heading's cosine and sine already taken: 'heading' is (cos, sin) of
  // base_pose.yaw_rad, to rounding.
  double TrueRange(int beam, const base::Pose2& base_pose, const Vec2& heading) const;
  // TrueRange(beams[i], base_poses[i], headings[i]) into out[i] for two beams at once, bit for
  // bit (RayCaster::CastPairUnlessInside).
  void TrueRanges(const std::array<int, 2>& beams, const std::array<base::Pose2, 2>& base_poses,
                  const std::array<Vec2, 2>& headings, std::array<double, 2>& out) const;

  // Returns the reported range of beam 'beam' measured with the robot at 'base_pose', drawing
  // its noise from 'rng'.
  float MeasureBeam(int beam, const base::Pose2& base_pose, Rng& rng) const;
  float MeasureBeam(int beam, const base::Pose2& base_pose, const Vec2& heading, Rng& rng) const;

  // Converts a true range to the reported value, drawing noise from 'rng' as documented above
  // (what MeasureBeam does with TrueRange's result).
  float Report(double true_range_m, Rng& rng) const;

  // Returns one whole scan taken with the robot standing still at 'base_pose', stamped 'stamp_s'.
  base::LaserScan Scan(const base::Pose2& base_pose, double stamp_s, Rng& rng) const;

  // Returns a scan with the metadata filled in and no ranges.
  base::LaserScan EmptyScan(double stamp_s) const;

  const LidarSpec& spec() const { return spec_; }

  // Returns the standard deviation of the range noise at true range 'range_m'. LDS-01 datasheet
  // precision (ROBOTIS e-Manual): +-10 mm from 120 to 499 mm, +-3.5 % of the range from 500 to
  // 3500 mm; we read each "+-" as one standard deviation.
  double NoiseStddev(double range_m) const {
    constexpr double kDatasheetNearLimitM = 0.5;
    constexpr double kDatasheetNearStddevM = 0.010;
    constexpr double kDatasheetFarFraction = 0.035;
    switch (spec_.noise) {
      case RangeNoise::kNone:
        return 0.0;
      case RangeNoise::kGaussian:
        return spec_.noise_stddev;
      case RangeNoise::kDatasheet:
        return range_m < kDatasheetNearLimitM ? kDatasheetNearStddevM
                                              : kDatasheetFarFraction * range_m;
    }
    return 0.0;
  }

 private:
  // Returns the world direction of beam 'beam' for a robot heading of 'yaw' = (cos, sin).
  Vec2 BeamDirection(int beam, const Vec2& yaw) const;
  // Returns the world position of base_scan for base_link at 'base_pose' heading 'yaw'.
  Vec2 BeamOrigin(const base::Pose2& base_pose, const Vec2& yaw) const;

  LidarSpec spec_;
  const RayCaster& caster_;
  std::vector<Vec2> local_dirs_;  // beam directions in base_scan, computed once
  // Scratch for Scan (which is logically const).
  mutable std::vector<Vec2> world_dirs_;
  mutable std::vector<double> ranges_;
  mutable RayCaster::FanScratch fan_scratch_;
};

// Inline, as the simulator calls them once a beam.
inline Vec2 Lidar::BeamDirection(int beam, const Vec2& yaw) const {
  const Vec2& local = local_dirs_[beam];
  return {yaw.x() * local.x() - yaw.y() * local.y(), yaw.y() * local.x() + yaw.x() * local.y()};
}

inline Vec2 Lidar::BeamOrigin(const base::Pose2& base_pose, const Vec2& yaw) const {
  // base_pose.Apply(mount), with the cosine and sine already taken (the same sums in the same
  // order, so the same bits).
  const Vec2& m = spec_.mount.translation();
  return {base_pose.x_m + yaw.x() * m.x() - yaw.y() * m.y(),
          base_pose.y_m + yaw.y() * m.x() + yaw.x() * m.y()};
}

inline double Lidar::TrueRange(int beam, const base::Pose2& base_pose, const Vec2& yaw) const {
  return caster_.CastUnlessInside(BeamOrigin(base_pose, yaw), BeamDirection(beam, yaw),
                                  spec_.range_max);
}

inline void Lidar::TrueRanges(const std::array<int, 2>& beams,
                              const std::array<base::Pose2, 2>& base_poses,
                              const std::array<Vec2, 2>& headings,
                              std::array<double, 2>& out) const {
  caster_.CastPairUnlessInside(
      {BeamOrigin(base_poses[0], headings[0]), BeamOrigin(base_poses[1], headings[1])},
      {BeamDirection(beams[0], headings[0]), BeamDirection(beams[1], headings[1])}, spec_.range_max,
      out);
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

inline float Lidar::MeasureBeam(int beam, const base::Pose2& base_pose, const Vec2& heading,
                                Rng& rng) const {
  return Report(TrueRange(beam, base_pose, heading), rng);
}

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_LIDAR_H_

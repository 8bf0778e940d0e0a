#include "tools/ros/firmware_topics.h"

#include <algorithm>
#include <cmath>

#include "mapper/odometry.h"
#include "sim/ground_truth_raster.h"
#include "sim/world_geometry.h"

namespace odolab::tools {
ros1::Twist2 TwistBetween(const base::Pose2& previous, const base::Pose2& pose, double dt_s) {
  if (!(dt_s > 0.0)) return {};
  const base::Pose2 step = previous.Inverse().Compose(pose);
  return {step.x_m / dt_s, step.y_m / dt_s, step.yaw_rad / dt_s};
}

ros1::Pose3 Lift(const base::Pose2& pose, double z_m) {
  return {pose.x_m, pose.y_m, z_m, pose.yaw_rad};
}

base::OccupancyValues TruthGrid(const sim::WorldSpec& world) {
  return sim::RasterValues(sim::RasterizeWorld(sim::BuildWorldGeometry(world), 0.05,
                                               {world.spawn.x_m, world.spawn.y_m}));
}

void PublishLatched(ros1::MessageSink& sink, const sim::RobotSpec& robot,
                    const base::OccupancyValues& truth, double stamp_s) {
  sink.Tf("/tf_static", stamp_s,
          {{stamp_s, "base_link", "base_scan", Lift(robot.lidar.mount, kBaseScanHeightM)}}, true);
  sink.OccupancyGrid("/map_truth", {stamp_s, "world", truth.resolution_m, truth.width, truth.height,
                                    Lift(truth.origin), &truth.data});
}

void PublishTruth(ros1::MessageSink& sink, const sim::TruthSample& sample,
                  const sim::TruthSample* previous) {
  sink.Odometry("/ground_truth/odom", sample.stamp_s, "world", "base_footprint", Lift(sample.pose),
                previous != nullptr
                    ? TwistBetween(previous->pose, sample.pose, sample.stamp_s - previous->stamp_s)
                    : ros1::Twist2{});
}

ros1::Scan ScanMessage(const base::LaserScan& scan) {
  const double last_beam = static_cast<double>(scan.ranges_m.size()) - 1.0;
  return {scan.stamp_s,
          "base_scan",
          scan.angle_min_rad,
          scan.angle_min_rad + scan.angle_increment_rad * last_beam,
          scan.angle_increment_rad,
          scan.time_increment_s,
          scan.scan_time_s,
          scan.range_min_m,
          scan.range_max_m,
          &scan.ranges_m};
}

FirmwareTopics::FirmwareTopics(ros1::MessageSink& sink, const sim::RobotSpec& robot,
                               const FirmwareTiming& timing)
    : sink_(sink),
      tick_rad_(2.0 * M_PI / robot.encoder.ticks_per_rev),
      timing_(timing),
      rng_(timing.seed, "bag") {}

void FirmwareTopics::Reset(const base::EncoderSample& raw) {
  offset_left_ = raw.left_ticks;
  offset_right_ = raw.right_ticks;
  have_previous_ = false;
  left_ = right_ = 0;
  have_last_ = false;
}

void FirmwareTopics::Publish(const base::EncoderSample& raw, const base::Pose2& odom_pose) {
  // The counters less those at the reset, wrapping as int32 as the firmware's would.
  const auto left_ticks =
      static_cast<std::int32_t>(mapper::TickDelta(offset_left_, raw.left_ticks));
  const auto right_ticks =
      static_cast<std::int32_t>(mapper::TickDelta(offset_right_, raw.right_ticks));
  if (have_previous_) {
    // The int32 difference, as a consumer of the wrapping counters computes it.
    left_ += mapper::TickDelta(previous_left_, left_ticks);
    right_ += mapper::TickDelta(previous_right_, right_ticks);
  }
  previous_left_ = left_ticks;
  previous_right_ = right_ticks;
  have_previous_ = true;

  const double late = timing_.jitter_s > 0.0 ? rng_.Uniform(0.0, timing_.jitter_s) : 0.0;
  if (timing_.drop_rate > 0.0 && rng_.Uniform() < timing_.drop_rate) {
    ++dropped_;
    return;
  }
  const double stamp = std::max(raw.stamp_s + late, last_stamp_ + 1e-6);  // never out of order
  const double dt = have_last_ ? stamp - last_stamp_ : 0.0;
  sink_.SensorState("/sensor_state", stamp, seq_++, left_ticks, right_ticks);
  ++published_;
  const double left_rad = static_cast<double>(left_) * tick_rad_;
  const double right_rad = static_cast<double>(right_) * tick_rad_;
  sink_.JointState("/joint_states", stamp, left_rad, right_rad,
                   dt > 0.0 ? (left_rad - last_left_rad_) / dt : 0.0,
                   dt > 0.0 ? (right_rad - last_right_rad_) / dt : 0.0);
  sink_.Odometry("/odom", stamp, "odom", "base_footprint", Lift(odom_pose),
                 have_last_ ? TwistBetween(last_pose_, odom_pose, dt) : ros1::Twist2{});
  sink_.Tf("/tf", stamp,
           {{stamp, "odom", "base_footprint", Lift(odom_pose)},
            {stamp, "base_footprint", "base_link", Lift(base::Pose2{}, kBaseLinkHeightM)}},
           false);
  last_pose_ = odom_pose;
  last_stamp_ = stamp;
  last_left_rad_ = left_rad;
  last_right_rad_ = right_rad;
  have_last_ = true;
}

}  // namespace odolab::tools

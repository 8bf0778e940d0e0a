#include "tools/ros/bag_writer.h"

#include <cmath>

#include "sim/rng.h"
#include "tools/ros/bag_file.h"

namespace odolab::tools {
namespace {

ros1::Pose3 Lift(const base::Pose2& pose, double z_m = 0.0) {
  return {pose.x_m, pose.y_m, z_m, pose.yaw_rad};
}

// The twist (child frame) that took 'previous' to 'pose' in 'dt_s'.
ros1::Twist2 TwistBetween(const base::Pose2& previous, const base::Pose2& pose, double dt_s) {
  if (!(dt_s > 0.0)) return {};
  const base::Pose2 step = previous.Inverse().Compose(pose);
  return {step.x_m / dt_s, step.y_m / dt_s, step.yaw_rad / dt_s};
}

}  // namespace

BagSummary WriteBag(const DriveRecord& record, const base::OccupancyValues& truth,
                    const BagOptions& options, const std::string& path) {
  BagSummary summary;
  ros1::BagFile bag(path);
  const sim::RobotSpec& robot = record.setup.robot;
  const double start_s = record.encoders.empty() ? 0.0 : record.encoders.front().stamp_s;

  // Latched: the static transform and the truth's map, at the start.
  bag.Tf("/tf_static", start_s,
         {{start_s, "base_link", "base_scan", Lift(robot.lidar.mount, kBaseScanHeightM)}}, true);
  bag.OccupancyGrid("/map_truth", {start_s, "world", truth.resolution_m, truth.width, truth.height,
                                   Lift(truth.origin), &truth.data});

  // The firmware's messages: each encoder sample with the odometry it gave (relative to the
  // start, as after the lab's reset), late and dropped on request.
  sim::Rng rng(options.seed, "bag");
  const double tick_rad = 2.0 * M_PI / robot.encoder.ticks_per_rev;
  const base::Pose2 origin =
      record.odometry.empty() ? base::Pose2{} : record.odometry.front().pose.Inverse();
  std::int64_t left = 0, right = 0;  // unwrapped ticks since the start
  double last_stamp = -1.0;
  bool have_last = false;
  base::Pose2 last_pose;
  double last_left_rad = 0.0, last_right_rad = 0.0;
  std::uint32_t seq = 0;
  for (std::size_t i = 0; i < record.encoders.size(); ++i) {
    const base::EncoderSample& e = record.encoders[i];
    if (i > 0) {
      // The int32 difference, as a consumer of the wrapping counters computes it.
      const base::EncoderSample& p = record.encoders[i - 1];
      left += static_cast<std::int32_t>(static_cast<std::uint32_t>(e.left_ticks) -
                                        static_cast<std::uint32_t>(p.left_ticks));
      right += static_cast<std::int32_t>(static_cast<std::uint32_t>(e.right_ticks) -
                                         static_cast<std::uint32_t>(p.right_ticks));
    }
    const double late = options.jitter_s > 0.0 ? rng.Uniform(0.0, options.jitter_s) : 0.0;
    if (options.drop_rate > 0.0 && rng.Uniform() < options.drop_rate) {
      ++summary.dropped;
      continue;
    }
    const double stamp = std::max(e.stamp_s + late, last_stamp + 1e-6);  // never out of order
    const double dt = have_last ? stamp - last_stamp : 0.0;
    bag.SensorState("/sensor_state", stamp, seq++, e.left_ticks, e.right_ticks);
    ++summary.sensor_states;
    const double left_rad = static_cast<double>(left) * tick_rad;
    const double right_rad = static_cast<double>(right) * tick_rad;
    bag.JointState("/joint_states", stamp, left_rad, right_rad,
                   dt > 0.0 ? (left_rad - last_left_rad) / dt : 0.0,
                   dt > 0.0 ? (right_rad - last_right_rad) / dt : 0.0);
    if (i < record.odometry.size()) {
      const base::Pose2 pose = origin.Compose(record.odometry[i].pose);
      bag.Odometry("/odom", stamp, "odom", "base_footprint", Lift(pose),
                   have_last ? TwistBetween(last_pose, pose, dt) : ros1::Twist2{});
      bag.Tf("/tf", stamp,
             {{stamp, "odom", "base_footprint", Lift(pose)},
              {stamp, "base_footprint", "base_link", Lift(base::Pose2{}, kBaseLinkHeightM)}},
             false);
      last_pose = pose;
    }
    last_stamp = stamp;
    last_left_rad = left_rad;
    last_right_rad = right_rad;
    have_last = true;
  }

  // The truth, on its own topic.
  for (std::size_t i = 0; i < record.truth.size(); ++i) {
    const sim::TruthSample& t = record.truth[i];
    const ros1::Twist2 twist = i == 0 ? ros1::Twist2{}
                                      : TwistBetween(record.truth[i - 1].pose, t.pose,
                                                     t.stamp_s - record.truth[i - 1].stamp_s);
    bag.Odometry("/ground_truth/odom", t.stamp_s, "world", "base_footprint", Lift(t.pose), twist);
  }

  for (const RecordedScan& s : record.scans) {
    const base::LaserScan& scan = s.scan;
    bag.LaserScan("/scan",
                  {scan.stamp_s, "base_scan", scan.angle_min_rad,
                   scan.angle_min_rad +
                       scan.angle_increment_rad * (static_cast<double>(scan.ranges_m.size()) - 1.0),
                   scan.angle_increment_rad, scan.time_increment_s, scan.scan_time_s,
                   scan.range_min_m, scan.range_max_m, &scan.ranges_m});
    ++summary.scans;
  }

  for (const CommandSample& c : record.commands) {
    bag.Twist("/cmd_vel", c.stamp_s, c.twist.linear_mps, c.twist.angular_radps);
    ++summary.commands;
  }

  const double end_s = record.encoders.empty() ? start_s : record.encoders.back().stamp_s;
  const double period = 1.0 / options.clock_rate_hz;
  for (std::int64_t k = 0; start_s + static_cast<double>(k) * period <= end_s + 1e-9; ++k) {
    bag.Clock("/clock", start_s + static_cast<double>(k) * period);
  }
  bag.Close();
  return summary;
}

}  // namespace odolab::tools

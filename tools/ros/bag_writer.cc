#include "tools/ros/bag_writer.h"

#include "tools/ros/bag_file.h"
#include "tools/ros/firmware_topics.h"

namespace odolab::tools {
BagSummary WriteBag(const DriveRecord& record, const base::OccupancyValues& truth,
                    const BagOptions& options, const std::string& path) {
  BagSummary summary;
  ros1::BagFile bag(path);
  const sim::RobotSpec& robot = record.setup.robot;
  const double start_s = record.encoders.empty() ? 0.0 : record.encoders.front().stamp_s;

  PublishLatched(bag, robot, truth, start_s);

  // The firmware's messages: each encoder sample with the odometry it gave (relative to the
  // start, as after the lab's reset) or Gazebo's (the truth at the same instant), late and
  // dropped on request.
  FirmwareTopics firmware(bag, robot, {options.jitter_s, options.drop_rate, options.seed});
  const base::Pose2 origin =
      record.odometry.empty() ? base::Pose2{} : record.odometry.front().pose.Inverse();
  const bool gazebo = options.odom == OdomSource::kGazebo;
  for (std::size_t i = 0; i < record.encoders.size() && i < record.odometry.size() &&
                          (!gazebo || i < record.truth.size());
       ++i) {
    firmware.Publish(record.encoders[i],
                     gazebo ? record.truth[i].pose : origin.Compose(record.odometry[i].pose));
  }
  summary.sensor_states = firmware.published();
  summary.dropped = firmware.dropped();

  // The truth, on its own topic.
  for (std::size_t i = 0; i < record.truth.size(); ++i) {
    PublishTruth(bag, record.truth[i], i > 0 ? &record.truth[i - 1] : nullptr);
  }

  for (const RecordedScan& s : record.scans) {
    bag.LaserScan("/scan", ScanMessage(s.scan));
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

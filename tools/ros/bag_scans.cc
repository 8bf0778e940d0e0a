#include "tools/ros/bag_scans.h"

#include <algorithm>

#include "mapper/base/input_error.h"
#include "mapper/map_metrics.h"
#include "tools/lab/mapping_run.h"
#include "tools/ros/bag_file.h"

namespace odolab::tools {
namespace {

base::Pose2 Flat(const ros1::Pose3& p) { return {p.x, p.y, p.yaw}; }

// The latest transform parent -> child in 'transforms', if any.
const ros1::Transform* Latest(const std::vector<ros1::Transform>& transforms,
                              const std::string& parent, const std::string& child) {
  const ros1::Transform* found = nullptr;
  for (const ros1::Transform& t : transforms) {
    if (t.parent == parent && t.child == child) found = &t;
  }
  return found;
}

// tf frame names may carry a leading slash (tf1's habit).
std::string Bare(const std::string& frame) {
  return !frame.empty() && frame.front() == '/' ? frame.substr(1) : frame;
}

}  // namespace

const char* BagPosesName(BagPoses poses) {
  switch (poses) {
    case BagPoses::kSensorState:
      return "sensor_state";
    case BagPoses::kOdom:
      return "odom";
    case BagPoses::kTf:
      return "tf";
  }
  return "";
}

BagScans ReadBagScans(const std::string& path, const BagScansOptions& options) {
  ros1::MappingTopics topics;
  try {
    topics =
        ros1::ReadMappingTopics(path, options.scan_topic,
                                options.poses == BagPoses::kSensorState ? options.sensor_topic : "",
                                options.poses == BagPoses::kOdom ? options.odom_topic : "");
  } catch (const ros1::BagInputError& e) {
    throw base::InputError(path, 0, "", e.detail());
  }
  for (ros1::Transform& t : topics.tf) {
    t.parent = Bare(t.parent);
    t.child = Bare(t.child);
  }
  for (ros1::Transform& t : topics.tf_static) {
    t.parent = Bare(t.parent);
    t.child = Bare(t.child);
  }
  BagScans out;

  // base_link in odom over time.
  std::vector<mapper::StampedPose> track;
  const auto add = [&](double t_s, const base::Pose2& pose) {
    if (!track.empty() && t_s < track.back().stamp_s) {
      ++out.out_of_order;
      return;
    }
    track.push_back({t_s, pose});
  };
  if (options.poses == BagPoses::kSensorState) {
    mapper::Odometry odometry(options.odometry);
    for (const ros1::SensorStateReading& s : topics.sensor_state) {
      // A header without a stamp: the time the bag received it.
      const double t = s.stamp_s > 0.0 ? s.stamp_s : s.receive_s;
      add(t, odometry.Update({t, s.left, s.right}));
    }
  } else if (options.poses == BagPoses::kOdom) {
    for (const ros1::PoseReading& p : topics.odom) add(p.stamp_s, Flat(p.pose));
  } else {
    // odom -> base_footprint (or straight to base_link), then base_footprint -> base_link.
    const ros1::Transform* footprint = Latest(topics.tf_static, "base_footprint", "base_link");
    if (footprint == nullptr) footprint = Latest(topics.tf, "base_footprint", "base_link");
    const base::Pose2 to_link = footprint != nullptr ? Flat(footprint->pose) : base::Pose2{};
    for (const ros1::Transform& t : topics.tf) {
      if (t.parent != "odom") continue;
      if (t.child == "base_footprint") add(t.stamp_s, Flat(t.pose).Compose(to_link));
      if (t.child == "base_link") add(t.stamp_s, Flat(t.pose));
    }
  }
  if (track.empty()) {
    const std::string what = options.poses == BagPoses::kSensorState ? options.sensor_topic
                             : options.poses == BagPoses::kOdom      ? options.odom_topic
                                                                     : "/tf odom -> base_footprint";
    throw base::InputError(path, 0, "",
                           std::string("--poses ") + BagPosesName(options.poses) + ": no poses (" +
                               what + " has no messages)");
  }
  out.pose_samples = static_cast<std::int64_t>(track.size());
  out.start_s = track.front().stamp_s;
  out.end_s = track.back().stamp_s;
  out.final_pose = track.back().pose;

  if (const ros1::Transform* mount = Latest(topics.tf_static, "base_link", "base_scan")) {
    out.mount = Flat(mount->pose);
    out.mount_source = "/tf_static";
  } else {
    out.mount = options.mount;
    out.mount_source = "the robot preset";
  }

  // A pose sample's period of slack at either end (the first scan may start just before the
  // first sample).
  const double slack =
      track.size() > 1 ? (out.end_s - out.start_s) / static_cast<double>(track.size() - 1) : 0.0;
  for (ros1::ScanReading& s : topics.scans) {
    const double last_beam_s =
        s.stamp_s + s.time_increment * (static_cast<double>(s.ranges.size()) - 1.0);
    if (s.ranges.empty() || s.stamp_s < out.start_s - slack || last_beam_s > out.end_s + slack) {
      ++out.scans_outside;
      continue;
    }
    BagScan placed;
    placed.scan.stamp_s = s.stamp_s;
    placed.scan.angle_min_rad = s.angle_min;
    placed.scan.angle_increment_rad = s.angle_increment;
    placed.scan.time_increment_s = s.time_increment;
    placed.scan.scan_time_s = s.scan_time;
    placed.scan.range_min_m = s.range_min;
    placed.scan.range_max_m = s.range_max;
    placed.scan.ranges_m = std::move(s.ranges);
    placed.pose = PoseAt(track, s.stamp_s).Compose(out.mount);
    placed.pose_end = PoseAt(track, last_beam_s).Compose(out.mount);
    out.scans.push_back(std::move(placed));
  }
  return out;
}

}  // namespace odolab::tools

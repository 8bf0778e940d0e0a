// C++17 (see bag_file.h): the only file that includes ROS headers.
#include "tools/ros/bag_file.h"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <turtlebot3_msgs/SensorState.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace odolab::ros1 {
namespace {

ros::Time Stamp(double t_s) { return ros::Time(std::max(t_s, 0.0)); }
ros::Time BagTime(double t_s) { return std::max(Stamp(t_s), ros::TIME_MIN); }

geometry_msgs::Quaternion YawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

// A latched connection's header, as a recorder stores one: given a header, rosbag writes it as
// it is, so it must carry the type, md5sum and definition rosbag would have filled in.
template <typename M>
boost::shared_ptr<ros::M_string> Latched(const M& message) {
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::datatype(message);
  (*header)["md5sum"] = ros::message_traits::md5sum(message);
  (*header)["message_definition"] = ros::message_traits::definition(message);
  (*header)["latching"] = "1";
  (*header)["callerid"] = "/odolab";
  return header;
}

}  // namespace

struct BagFile::Impl {
  std::string path;
  rosbag::Bag bag;

  template <typename M>
  void Write(const std::string& topic, double stamp_s, const M& message, bool latched = false) {
    try {
      if (latched) {
        bag.write(topic, BagTime(stamp_s), message, Latched(message));
      } else {
        bag.write(topic, BagTime(stamp_s), message);
      }
    } catch (const rosbag::BagException& e) {
      throw std::runtime_error("bag " + path + ": " + e.what());
    }
  }
};

BagFile::BagFile(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  try {
    impl_->bag.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("bag " + path + ": " + e.what());
  }
}

BagFile::~BagFile() = default;

void BagFile::SensorState(const std::string& topic, double stamp_s, std::uint32_t seq,
                          std::int32_t left_ticks, std::int32_t right_ticks) {
  turtlebot3_msgs::SensorState state;
  state.header.seq = seq;
  state.header.stamp = Stamp(stamp_s);
  state.torque = true;
  state.left_encoder = left_ticks;
  state.right_encoder = right_ticks;
  state.battery = 12.2f;
  impl_->Write(topic, stamp_s, state);
}

void BagFile::JointState(const std::string& topic, double stamp_s, double left_rad,
                         double right_rad, double left_radps, double right_radps) {
  sensor_msgs::JointState joints;
  joints.header.stamp = Stamp(stamp_s);
  joints.name = {"wheel_left_joint", "wheel_right_joint"};
  joints.position = {left_rad, right_rad};
  joints.velocity = {left_radps, right_radps};
  impl_->Write(topic, stamp_s, joints);
}

void BagFile::Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                       const std::string& child, const Pose3& pose, const Twist2& twist) {
  nav_msgs::Odometry odom;
  odom.header.stamp = Stamp(stamp_s);
  odom.header.frame_id = frame;
  odom.child_frame_id = child;
  odom.pose.pose.position.x = pose.x;
  odom.pose.pose.position.y = pose.y;
  odom.pose.pose.position.z = pose.z;
  odom.pose.pose.orientation = YawQuaternion(pose.yaw);
  odom.twist.twist.linear.x = twist.vx;
  odom.twist.twist.linear.y = twist.vy;
  odom.twist.twist.angular.z = twist.wz;
  impl_->Write(topic, stamp_s, odom);
}

void BagFile::Tf(const std::string& topic, double stamp_s, const std::vector<Transform>& transforms,
                 bool latched) {
  tf2_msgs::TFMessage message;
  for (const Transform& t : transforms) {
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = Stamp(t.stamp_s);
    tf.header.frame_id = t.parent;
    tf.child_frame_id = t.child;
    tf.transform.translation.x = t.pose.x;
    tf.transform.translation.y = t.pose.y;
    tf.transform.translation.z = t.pose.z;
    tf.transform.rotation = YawQuaternion(t.pose.yaw);
    message.transforms.push_back(tf);
  }
  impl_->Write(topic, stamp_s, message, latched);
}

void BagFile::LaserScan(const std::string& topic, const Scan& s) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = Stamp(s.stamp_s);
  scan.header.frame_id = s.frame_id;
  scan.angle_min = static_cast<float>(s.angle_min);
  scan.angle_max = static_cast<float>(s.angle_max);
  scan.angle_increment = static_cast<float>(s.angle_increment);
  scan.time_increment = static_cast<float>(s.time_increment);
  scan.scan_time = static_cast<float>(s.scan_time);
  scan.range_min = static_cast<float>(s.range_min);
  scan.range_max = static_cast<float>(s.range_max);
  if (s.ranges != nullptr) scan.ranges = *s.ranges;
  impl_->Write(topic, s.stamp_s, scan);
}

void BagFile::Twist(const std::string& topic, double stamp_s, double linear_mps,
                    double angular_radps) {
  geometry_msgs::Twist twist;
  twist.linear.x = linear_mps;
  twist.angular.z = angular_radps;
  impl_->Write(topic, stamp_s, twist);
}

void BagFile::Clock(const std::string& topic, double stamp_s) {
  rosgraph_msgs::Clock clock;
  clock.clock = Stamp(stamp_s);
  impl_->Write(topic, stamp_s, clock);
}

void BagFile::OccupancyGrid(const std::string& topic, const Grid& g) {
  nav_msgs::OccupancyGrid grid;
  grid.header.stamp = Stamp(g.stamp_s);
  grid.header.frame_id = g.frame_id;
  grid.info.map_load_time = Stamp(g.stamp_s);
  grid.info.resolution = static_cast<float>(g.resolution);
  grid.info.width = static_cast<std::uint32_t>(g.width);
  grid.info.height = static_cast<std::uint32_t>(g.height);
  grid.info.origin.position.x = g.origin.x;
  grid.info.origin.position.y = g.origin.y;
  grid.info.origin.orientation = YawQuaternion(g.origin.yaw);
  if (g.data != nullptr) grid.data = *g.data;
  impl_->Write(topic, g.stamp_s, grid, true);
}

void BagFile::Close() {
  try {
    impl_->bag.close();
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("bag " + impl_->path + ": " + e.what());
  }
}

namespace {

// The connection of 'topic' in 'bag', checked to carry M. Throws BagInputError.
template <typename M>
void RequireTopic(rosbag::Bag& bag, const std::string& path, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  const std::vector<const rosbag::ConnectionInfo*> connections = view.getConnections();
  if (connections.empty()) {
    std::string topics;
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      topics += (topics.empty() ? "" : ", ") + c->topic + " (" + c->datatype + ")";
    }
    throw BagInputError(path + ": " + topic + ": no such topic (the bag has " +
                        (topics.empty() ? std::string("none") : topics) + ")");
  }
  for (const rosbag::ConnectionInfo* c : connections) {
    if (c->md5sum != ros::message_traits::md5sum<M>()) {
      throw BagInputError(path + ": " + topic + ": is " + c->datatype + " [" + c->md5sum +
                          "], not " + ros::message_traits::datatype<M>() + " [" +
                          ros::message_traits::md5sum<M>() + "]");
    }
  }
}

}  // namespace

CalibrationTopics ReadCalibrationTopics(const std::string& path, const std::string& sensor_topic,
                                        const std::string& cmd_topic) {
  CalibrationTopics topics;
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw BagInputError(path + ": not a ROS 1 bag (" + e.what() + ")");
  }
  try {
    RequireTopic<turtlebot3_msgs::SensorState>(bag, path, sensor_topic);
    RequireTopic<geometry_msgs::Twist>(bag, path, cmd_topic);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{sensor_topic, cmd_topic}));
    const double start = view.getBeginTime().toSec();
    for (const rosbag::MessageInstance& m : view) {
      const double t = m.getTime().toSec() - start;
      if (m.getTopic() == sensor_topic) {
        const auto state = m.instantiate<turtlebot3_msgs::SensorState>();
        topics.sensor_state.push_back(
            {t, state->header.stamp.toSec(), state->left_encoder, state->right_encoder});
      } else {
        const auto twist = m.instantiate<geometry_msgs::Twist>();
        topics.cmd_vel.push_back({t, twist->linear.x, twist->angular.z});
      }
    }
  } catch (const rosbag::BagException& e) {
    throw BagInputError(path + ": " + e.what());
  } catch (const ros::Exception& e) {  // a message that does not deserialise
    throw BagInputError(path + ": " + e.what());
  }
  return topics;
}

}  // namespace odolab::ros1

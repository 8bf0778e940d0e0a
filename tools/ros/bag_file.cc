// C++17 (see bag_file.h): the only file that includes ROS headers.
#include "tools/ros/bag_file.h"

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tools/ros/ros_messages.h"

namespace odolab::ros1 {
namespace {

ros::Time BagTime(double t_s) { return msg::Stamp(t_s); }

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
  impl_->Write(topic, stamp_s, msg::SensorState(stamp_s, seq, left_ticks, right_ticks));
}

void BagFile::JointState(const std::string& topic, double stamp_s, double left_rad,
                         double right_rad, double left_radps, double right_radps) {
  impl_->Write(topic, stamp_s,
               msg::JointState(stamp_s, left_rad, right_rad, left_radps, right_radps));
}

void BagFile::Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                       const std::string& child, const Pose3& pose, const Twist2& twist) {
  impl_->Write(topic, stamp_s, msg::Odometry(stamp_s, frame, child, pose, twist));
}

void BagFile::Tf(const std::string& topic, double stamp_s, const std::vector<Transform>& transforms,
                 bool latched) {
  impl_->Write(topic, stamp_s, msg::Tf(transforms), latched);
}

void BagFile::LaserScan(const std::string& topic, const Scan& s) {
  impl_->Write(topic, s.stamp_s, msg::LaserScan(s));
}

void BagFile::Twist(const std::string& topic, double stamp_s, double linear_mps,
                    double angular_radps) {
  impl_->Write(topic, stamp_s, msg::Twist(linear_mps, angular_radps));
}

void BagFile::Clock(const std::string& topic, double stamp_s) {
  impl_->Write(topic, stamp_s, msg::Clock(stamp_s));
}

void BagFile::OccupancyGrid(const std::string& topic, const Grid& g) {
  impl_->Write(topic, g.stamp_s, msg::OccupancyGrid(g), true);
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
    throw BagInputError(path, topic + ": no such topic (the bag has " +
                                  (topics.empty() ? std::string("none") : topics) + ")");
  }
  for (const rosbag::ConnectionInfo* c : connections) {
    if (c->md5sum != ros::message_traits::md5sum<M>()) {
      throw BagInputError(path, topic + ": is " + c->datatype + " [" + c->md5sum + "], not " +
                                    ros::message_traits::datatype<M>() + " [" +
                                    ros::message_traits::md5sum<M>() + "]");
    }
  }
}

void OpenForReading(rosbag::Bag& bag, const std::string& path) {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw BagInputError(path, std::string("not a ROS 1 bag (") + e.what() + ")");
  }
}

bool HasTopic(rosbag::Bag& bag, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  return !view.getConnections().empty();
}

double Yaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Pose3 FromRos(const geometry_msgs::Pose& p) {
  return {p.position.x, p.position.y, p.position.z, Yaw(p.orientation)};
}

void AppendTransforms(const tf2_msgs::TFMessage& message, std::vector<Transform>& out) {
  for (const geometry_msgs::TransformStamped& t : message.transforms) {
    const geometry_msgs::Vector3& v = t.transform.translation;
    out.push_back({t.header.stamp.toSec(), t.header.frame_id, t.child_frame_id,
                   Pose3{v.x, v.y, v.z, Yaw(t.transform.rotation)}});
  }
}

}  // namespace

CalibrationTopics ReadCalibrationTopics(const std::string& path, const std::string& sensor_topic,
                                        const std::string& cmd_topic) {
  CalibrationTopics topics;
  rosbag::Bag bag;
  OpenForReading(bag, path);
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
    throw BagInputError(path, e.what());
  } catch (const ros::Exception& e) {  // a message that does not deserialise
    throw BagInputError(path, e.what());
  }
  return topics;
}

GridReading ReadLastGrid(const std::string& path, const std::string& topic) {
  rosbag::Bag bag;
  OpenForReading(bag, path);
  GridReading grid;
  try {
    RequireTopic<nav_msgs::OccupancyGrid>(bag, path, topic);
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    boost::shared_ptr<nav_msgs::OccupancyGrid> last;
    for (const rosbag::MessageInstance& m : view) last = m.instantiate<nav_msgs::OccupancyGrid>();
    if (!last) throw BagInputError(path, topic + ": no message");
    grid.stamp_s = last->header.stamp.toSec();
    grid.frame_id = last->header.frame_id;
    grid.resolution = last->info.resolution;
    grid.width = static_cast<int>(last->info.width);
    grid.height = static_cast<int>(last->info.height);
    grid.origin = FromRos(last->info.origin);
    grid.data = last->data;
  } catch (const rosbag::BagException& e) {
    throw BagInputError(path, e.what());
  } catch (const ros::Exception& e) {
    throw BagInputError(path, e.what());
  }
  return grid;
}

MappingTopics ReadMappingTopics(const std::string& path, const std::string& scan_topic,
                                const std::string& sensor_topic, const std::string& odom_topic) {
  rosbag::Bag bag;
  OpenForReading(bag, path);
  MappingTopics topics;
  try {
    RequireTopic<sensor_msgs::LaserScan>(bag, path, scan_topic);
    std::vector<std::string> wanted{scan_topic};
    if (!sensor_topic.empty()) {
      RequireTopic<turtlebot3_msgs::SensorState>(bag, path, sensor_topic);
      wanted.push_back(sensor_topic);
    }
    if (!odom_topic.empty()) {
      RequireTopic<nav_msgs::Odometry>(bag, path, odom_topic);
      wanted.push_back(odom_topic);
    }
    for (const char* tf_topic : {"/tf", "/tf_static"}) {
      if (HasTopic(bag, tf_topic)) {
        RequireTopic<tf2_msgs::TFMessage>(bag, path, tf_topic);
        wanted.push_back(tf_topic);
      }
    }
    rosbag::View view(bag, rosbag::TopicQuery(wanted));
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      if (topic == scan_topic) {
        const auto s = m.instantiate<sensor_msgs::LaserScan>();
        topics.scans.push_back({s->header.stamp.toSec(), s->header.frame_id, s->angle_min,
                                s->angle_increment, s->time_increment, s->scan_time, s->range_min,
                                s->range_max, s->ranges});
      } else if (topic == sensor_topic) {
        const auto state = m.instantiate<turtlebot3_msgs::SensorState>();
        topics.sensor_state.push_back({m.getTime().toSec(), state->header.stamp.toSec(),
                                       state->left_encoder, state->right_encoder});
      } else if (topic == odom_topic) {
        const auto odom = m.instantiate<nav_msgs::Odometry>();
        topics.odom.push_back({odom->header.stamp.toSec(), FromRos(odom->pose.pose)});
      } else if (topic == "/tf") {
        AppendTransforms(*m.instantiate<tf2_msgs::TFMessage>(), topics.tf);
      } else {
        AppendTransforms(*m.instantiate<tf2_msgs::TFMessage>(), topics.tf_static);
      }
    }
  } catch (const rosbag::BagException& e) {
    throw BagInputError(path, e.what());
  } catch (const ros::Exception& e) {
    throw BagInputError(path, e.what());
  }
  return topics;
}

}  // namespace odolab::ros1

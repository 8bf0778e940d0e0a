// C++17 (see messages.h): roscpp.
#include "tools/ros/live_node.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>

#include <map>
#include <stdexcept>
#include <utility>

#include "tools/ros/ros_messages.h"

namespace odolab::ros1 {
namespace {

// Messages a publisher keeps per subscriber before it drops the oldest: several seconds of the
// fastest topic, so that a slow subscriber of a run faster than real time loses nothing.
constexpr std::uint32_t kQueueSize = 1000;

}  // namespace

struct LiveNode::Impl {
  std::unique_ptr<ros::NodeHandle> node;
  ros::CallbackQueue queue;
  std::map<std::string, ros::Publisher> publishers;
  ros::Subscriber cmd_vel, reset;
  NodeInputs inputs;

  template <typename M>
  void Publish(const std::string& topic, const M& message, bool latched = false) {
    auto it = publishers.find(topic);
    if (it == publishers.end()) {
      it = publishers.emplace(topic, node->advertise<M>(topic, kQueueSize, latched)).first;
    }
    it->second.publish(message);
  }
};

LiveNode::LiveNode(const std::string& name) : impl_(std::make_unique<Impl>()) {
  if (!ros::isInitialized()) {
    ros::M_string remappings;
    ros::init(remappings, name, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  }
  if (!ros::master::check()) {
    throw std::runtime_error("ros: no ROS master answers at " + ros::master::getURI() +
                             " (start roscore, or set ROS_MASTER_URI)");
  }
  impl_->node = std::make_unique<ros::NodeHandle>();
  impl_->node->setCallbackQueue(&impl_->queue);
  ros::param::set("/use_sim_time", true);
  Impl* impl = impl_.get();
  impl_->cmd_vel = impl_->node->subscribe<geometry_msgs::Twist>(
      "cmd_vel", 100, [impl](const geometry_msgs::Twist::ConstPtr& twist) {
        impl->inputs.have_command = true;
        impl->inputs.linear_x = twist->linear.x;
        impl->inputs.angular_z = twist->angular.z;
      });
  impl_->reset = impl_->node->subscribe<std_msgs::Empty>(
      "reset", 10, [impl](const std_msgs::Empty::ConstPtr&) { ++impl->inputs.resets; });
}

LiveNode::~LiveNode() {
  impl_->cmd_vel.shutdown();
  impl_->reset.shutdown();
  impl_->publishers.clear();
  impl_->node.reset();
}

void LiveNode::SensorState(const std::string& topic, double stamp_s, std::uint32_t seq,
                           std::int32_t left_ticks, std::int32_t right_ticks) {
  impl_->Publish(topic, msg::SensorState(stamp_s, seq, left_ticks, right_ticks));
}

void LiveNode::JointState(const std::string& topic, double stamp_s, double left_rad,
                          double right_rad, double left_radps, double right_radps) {
  impl_->Publish(topic, msg::JointState(stamp_s, left_rad, right_rad, left_radps, right_radps));
}

void LiveNode::Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                        const std::string& child, const Pose3& pose, const Twist2& twist) {
  impl_->Publish(topic, msg::Odometry(stamp_s, frame, child, pose, twist));
}

void LiveNode::Tf(const std::string& topic, double, const std::vector<Transform>& transforms,
                  bool latched) {
  impl_->Publish(topic, msg::Tf(transforms), latched);
}

void LiveNode::LaserScan(const std::string& topic, const Scan& scan) {
  impl_->Publish(topic, msg::LaserScan(scan));
}

void LiveNode::Twist(const std::string& topic, double, double linear_mps, double angular_radps) {
  impl_->Publish(topic, msg::Twist(linear_mps, angular_radps));
}

void LiveNode::Clock(const std::string& topic, double stamp_s) {
  impl_->Publish(topic, msg::Clock(stamp_s));
}

void LiveNode::OccupancyGrid(const std::string& topic, const Grid& grid) {
  impl_->Publish(topic, msg::OccupancyGrid(grid), true);
}

NodeInputs LiveNode::Poll() {
  impl_->queue.callAvailable();
  return std::exchange(impl_->inputs, NodeInputs{});
}

bool LiveNode::ok() const { return ros::ok(); }

std::string LiveNode::master_uri() const { return ros::master::getURI(); }

}  // namespace odolab::ros1

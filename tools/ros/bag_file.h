// BagFile: a ROS 1 bag written through librosbag, one method per message type odolab writes.
// Debian's ROS 1 message headers need C++17 (they use std::allocator<void>::rebind, which C++20
// removed), so this file and bag_file.cc use only the standard library and plain values: the
// rest of odolab, in C++20, never sees a ROS header.
#ifndef ODOLAB_TOOLS_ROS_BAG_FILE_H_
#define ODOLAB_TOOLS_ROS_BAG_FILE_H_

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace odolab::ros1 {

// A planar pose lifted to 3D: (x, y, z) and a yaw about z.
struct Pose3 {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

struct Transform {
  double stamp_s = 0.0;
  std::string parent, child;
  Pose3 pose;
};

// Planar velocities in the child frame.
struct Twist2 {
  double vx = 0.0, vy = 0.0, wz = 0.0;
};

struct Scan {
  double stamp_s = 0.0;
  std::string frame_id;
  double angle_min = 0.0, angle_max = 0.0, angle_increment = 0.0, time_increment = 0.0;
  double scan_time = 0.0, range_min = 0.0, range_max = 0.0;
  const std::vector<float>* ranges = nullptr;
};

struct Grid {
  double stamp_s = 0.0;
  std::string frame_id;
  double resolution = 0.0;
  int width = 0, height = 0;
  Pose3 origin;
  const std::vector<std::int8_t>* data = nullptr;
};

class BagFile {
 public:
  // Opens 'path' for writing (truncated). Throws std::runtime_error naming it.
  explicit BagFile(const std::string& path);
  ~BagFile();
  BagFile(const BagFile&) = delete;
  BagFile& operator=(const BagFile&) = delete;

  // Each message goes on 'topic' at receive time 'stamp_s' (never before 1 ns: rosbag refuses
  // time 0), its header stamped 'stamp_s'. Throws std::runtime_error on a failed write.
  // turtlebot3_msgs/SensorState, as the real robot fills it (torque on, 12.2 V).
  void SensorState(const std::string& topic, double stamp_s, std::uint32_t seq,
                   std::int32_t left_ticks, std::int32_t right_ticks);
  // sensor_msgs/JointState of the two wheel joints: positions (rad) and velocities (rad/s).
  void JointState(const std::string& topic, double stamp_s, double left_rad, double right_rad,
                  double left_radps, double right_radps);
  // nav_msgs/Odometry of 'child' in 'frame'.
  void Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                const std::string& child, const Pose3& pose, const Twist2& twist);
  // tf2_msgs/TFMessage; 'latched' marks the connection latching (/tf_static).
  void Tf(const std::string& topic, double stamp_s, const std::vector<Transform>& transforms,
          bool latched);
  void LaserScan(const std::string& topic, const Scan& scan);
  // geometry_msgs/Twist (planar: linear.x, angular.z).
  void Twist(const std::string& topic, double stamp_s, double linear_mps, double angular_radps);
  // rosgraph_msgs/Clock.
  void Clock(const std::string& topic, double stamp_s);
  // nav_msgs/OccupancyGrid, latched.
  void OccupancyGrid(const std::string& topic, const Grid& grid);
  // Writes the index and closes the file. Throws std::runtime_error on failure.
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What the lab's calibration nodes read from a bag, in the bag's time order: each message's
// arrival (the bag's receive time, from the bag's first message) and contents.
struct SensorStateReading {
  double receive_s = 0.0;
  double stamp_s = 0.0;  // header stamp, absolute
  std::int32_t left = 0, right = 0;
};
struct TwistReading {
  double receive_s = 0.0;
  double linear_x = 0.0, angular_z = 0.0;
};
struct CalibrationTopics {
  std::vector<SensorStateReading> sensor_state;
  std::vector<TwistReading> cmd_vel;
};

// A bag that cannot be read as asked (not a bag, a topic missing or of another type): the
// caller reports it as bad input. what() says which.
struct BagInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads 'sensor_topic' (turtlebot3_msgs/SensorState) and 'cmd_topic' (geometry_msgs/Twist).
// Throws BagInputError.
CalibrationTopics ReadCalibrationTopics(const std::string& path, const std::string& sensor_topic,
                                        const std::string& cmd_topic);

}  // namespace odolab::ros1

#endif  // ODOLAB_TOOLS_ROS_BAG_FILE_H_

// BagFile: a ROS 1 bag written through librosbag (a MessageSink, tools/ros/messages.h), and the
// readers of what odolab takes from bags: the lab's calibration topics, the topics to map, a
// map. Plain values only: bag_file.cc is one of the two C++17 files with ROS headers.
#ifndef ODOLAB_TOOLS_ROS_BAG_FILE_H_
#define ODOLAB_TOOLS_ROS_BAG_FILE_H_

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/ros/messages.h"

namespace odolab::ros1 {

class BagFile : public MessageSink {
 public:
  // Opens 'path' for writing (truncated). Throws std::runtime_error naming it.
  explicit BagFile(const std::string& path);
  ~BagFile() override;
  BagFile(const BagFile&) = delete;
  BagFile& operator=(const BagFile&) = delete;

  // Each message is received at its stamp (never before 1 ns: rosbag refuses time 0).
  void SensorState(const std::string& topic, double stamp_s, std::uint32_t seq,
                   std::int32_t left_ticks, std::int32_t right_ticks) override;
  void JointState(const std::string& topic, double stamp_s, double left_rad, double right_rad,
                  double left_radps, double right_radps) override;
  void Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                const std::string& child, const Pose3& pose, const Twist2& twist) override;
  void Tf(const std::string& topic, double stamp_s, const std::vector<Transform>& transforms,
          bool latched) override;
  void LaserScan(const std::string& topic, const Scan& scan) override;
  void Twist(const std::string& topic, double stamp_s, double linear_mps,
             double angular_radps) override;
  void Clock(const std::string& topic, double stamp_s) override;
  void OccupancyGrid(const std::string& topic, const Grid& grid) override;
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
// caller reports it as bad input. what() says which, after the bag's path; detail() without it.
struct BagInputError : std::runtime_error {
  BagInputError(const std::string& path, const std::string& detail)
      : std::runtime_error(path + ": " + detail), detail_(detail) {}
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

// Reads 'sensor_topic' (turtlebot3_msgs/SensorState) and 'cmd_topic' (geometry_msgs/Twist).
// Throws BagInputError.
CalibrationTopics ReadCalibrationTopics(const std::string& path, const std::string& sensor_topic,
                                        const std::string& cmd_topic);

// A nav_msgs/OccupancyGrid read from a bag.
struct GridReading {
  double stamp_s = 0.0;
  std::string frame_id;
  double resolution = 0.0;
  int width = 0, height = 0;
  Pose3 origin;
  std::vector<std::int8_t> data;
};

// The last message on 'topic' (nav_msgs/OccupancyGrid): what `rosbag record /map` kept of a
// mapping node's map. Throws BagInputError.
GridReading ReadLastGrid(const std::string& path, const std::string& topic);

// What a mapper needs from a bag, in time order (header stamps, absolute s).
struct ScanReading {
  double stamp_s = 0.0;
  std::string frame_id;
  double angle_min = 0.0, angle_increment = 0.0, time_increment = 0.0, scan_time = 0.0;
  double range_min = 0.0, range_max = 0.0;
  std::vector<float> ranges;
};
struct PoseReading {
  double stamp_s = 0.0;
  Pose3 pose;
};
struct MappingTopics {
  std::vector<ScanReading> scans;
  std::vector<SensorStateReading> sensor_state;  // when asked for
  std::vector<PoseReading> odom;                 // nav_msgs/Odometry poses, when asked for
  // Every tf2_msgs/TFMessage transform on /tf and /tf_static, in bag order.
  std::vector<Transform> tf;
  std::vector<Transform> tf_static;
};

// Reads 'scan_topic' (sensor_msgs/LaserScan), and, when not empty, 'sensor_topic'
// (turtlebot3_msgs/SensorState) and 'odom_topic' (nav_msgs/Odometry); /tf and /tf_static when
// the bag has them. Throws BagInputError.
MappingTopics ReadMappingTopics(const std::string& path, const std::string& scan_topic,
                                const std::string& sensor_topic, const std::string& odom_topic);

}  // namespace odolab::ros1

#endif  // ODOLAB_TOOLS_ROS_BAG_FILE_H_

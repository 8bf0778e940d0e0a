// FirmwareTopics: what the TurtleBot3's firmware (and Gazebo's model) publishes from each encoder
// sample: /sensor_state (int32 ticks), /joint_states, /odom (odom -> base_footprint, from the
// origin after the lab's reset) and /tf (odom -> base_footprint -> base_link). Shared by the bag
// writer and the live node, so a bag and a live run carry the same messages.
#ifndef ODOLAB_TOOLS_ROS_FIRMWARE_TOPICS_H_
#define ODOLAB_TOOLS_ROS_FIRMWARE_TOPICS_H_

#include <cstdint>

#include "mapper/base/messages.h"
#include "mapper/base/occupancy_values.h"
#include "sim/rng.h"
#include "sim/robot_spec.h"
#include "sim/truth_sensor.h"
#include "sim/world_spec.h"
#include "tools/ros/messages.h"

namespace odolab::tools {

// Height of base_link above base_footprint, and of base_scan above base_link (the Waffle Pi's
// URDF), for the 3D transforms of a 2D robot.
inline constexpr double kBaseLinkHeightM = 0.010;
inline constexpr double kBaseScanHeightM = 0.122;

// Returns 'pose' in 3D at height 'z_m'.
ros1::Pose3 Lift(const base::Pose2& pose, double z_m = 0.0);

// The twist (child frame) that took 'previous' to 'pose' in 'dt_s' (zero when dt_s <= 0).
ros1::Twist2 TwistBetween(const base::Pose2& previous, const base::Pose2& pose, double dt_s);

// The truth on its own topic, /ground_truth/odom (world -> base_footprint), its twist from
// 'previous' (the sample before it, if any).
void PublishTruth(ros1::MessageSink& sink, const sim::TruthSample& sample,
                  const sim::TruthSample* previous);

// A LiDAR revolution as the LDS-01 driver (and Gazebo's sensor) publishes it in base_scan;
// the message points into 'scan', which must outlive it.
ros1::Scan ScanMessage(const base::LaserScan& scan);

// The world's ground truth as /map_truth carries it: rasterised at 0.05 m around the spawn.
base::OccupancyValues TruthGrid(const sim::WorldSpec& world);

// The latched messages, at 'stamp_s': /tf_static (base_link -> base_scan at the preset's mount)
// and /map_truth ('truth', in the frame "world").
void PublishLatched(ros1::MessageSink& sink, const sim::RobotSpec& robot,
                    const base::OccupancyValues& truth, double stamp_s);

// What /odom (and tf odom -> base_footprint) carries.
enum class OdomSource {
  kFirmware,  // the robot's wheel odometry (nominal radius and separation), from the origin
  kGazebo,    // the true pose in the world, as the TurtleBot3's Gazebo diff-drive plugin
              // (odometrySource world) publishes it
};

// A real robot's timing: each firmware message (/sensor_state with its /joint_states, /odom
// and /tf) stamped up to 'jitter_s' late (uniform) and dropped with probability 'drop_rate',
// drawn from the "bag" stream of 'seed'.
struct FirmwareTiming {
  double jitter_s = 0.0;
  double drop_rate = 0.0;
  std::uint64_t seed = 1;
};

class FirmwareTopics {
 public:
  FirmwareTopics(ros1::MessageSink& sink, const sim::RobotSpec& robot,
                 const FirmwareTiming& timing);

  // Publishes the encoder sample (its raw counters less those at the last reset, wrapping as
  // int32) with the odometry pose it gave (in odom), unless the timing drops it.
  void Publish(const base::EncoderSample& raw, const base::Pose2& odom_pose);
  // The lab's reset (std_msgs/Empty on `reset`): the counters read zero at 'raw' (the latest
  // sample); the caller restarts its odometry at the origin.
  void Reset(const base::EncoderSample& raw);

  std::int64_t published() const { return published_; }
  std::int64_t dropped() const { return dropped_; }

 private:
  ros1::MessageSink& sink_;
  double tick_rad_;
  FirmwareTiming timing_;
  sim::Rng rng_;
  std::int32_t offset_left_ = 0, offset_right_ = 0;  // raw counters at the last reset
  bool have_previous_ = false;  // a sample since the start or the reset, published or not
  std::int32_t previous_left_ = 0, previous_right_ = 0;  // its reported counters
  std::int64_t left_ = 0, right_ = 0;                    // unwrapped reported ticks
  bool have_last_ = false;                               // a published sample since then
  double last_stamp_ = -1.0;
  base::Pose2 last_pose_;
  double last_left_rad_ = 0.0, last_right_rad_ = 0.0;
  std::uint32_t seq_ = 0;
  std::int64_t published_ = 0, dropped_ = 0;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_ROS_FIRMWARE_TOPICS_H_

// Tests for tools/ros/live_robot.h and firmware_topics.h without a ROS graph: the live loop
// against a sink that keeps every message and inputs scripted by simulated time.
#include "tools/ros/live_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "mapper/base/input_error.h"
#include "tools/ros/firmware_topics.h"

namespace odolab::tools {
namespace {

struct State {
  double stamp_s;
  std::uint32_t seq;
  std::int32_t left, right;
};
struct Odom {
  double stamp_s;
  std::string frame;
  ros1::Pose3 pose;
};

// Keeps what the robot sends.
class RecordingSink : public ros1::MessageSink {
 public:
  void SensorState(const std::string&, double stamp_s, std::uint32_t seq, std::int32_t left,
                   std::int32_t right) override {
    states.push_back({stamp_s, seq, left, right});
  }
  void JointState(const std::string&, double, double left_rad, double right_rad, double,
                  double) override {
    joints.push_back({left_rad, right_rad});
  }
  void Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                const std::string&, const ros1::Pose3& pose, const ros1::Twist2&) override {
    odom[topic].push_back({stamp_s, frame, pose});
  }
  void Tf(const std::string& topic, double, const std::vector<ros1::Transform>& transforms,
          bool latched) override {
    tf[topic].push_back(transforms);
    if (latched) ++latched_messages;
  }
  void LaserScan(const std::string&, const ros1::Scan& scan) override {
    scans.push_back(scan.stamp_s);
  }
  void Twist(const std::string&, double, double, double) override { ++twists; }
  void Clock(const std::string&, double stamp_s) override { clock.push_back(stamp_s); }
  void OccupancyGrid(const std::string& topic, const ros1::Grid& grid) override {
    grids.push_back(topic);
    EXPECT_GT(grid.width, 0);
    ++latched_messages;
  }

  std::vector<State> states;
  std::vector<std::pair<double, double>> joints;
  std::map<std::string, std::vector<Odom>> odom;
  std::map<std::string, std::vector<std::vector<ros1::Transform>>> tf;
  std::vector<double> scans, clock;
  std::vector<std::string> grids;
  int twists = 0, latched_messages = 0;
};

// Inputs by poll: the loop polls once per physics step (5 ms), so poll k is simulated t = k dt.
class ScriptedInputs : public ros1::LiveInputs {
 public:
  explicit ScriptedInputs(std::function<ros1::NodeInputs(double t_s)> script)
      : script_(std::move(script)) {}
  ros1::NodeInputs Poll() override { return script_(0.005 * static_cast<double>(polls_++)); }
  bool ok() const override { return true; }

 private:
  std::function<ros1::NodeInputs(double)> script_;
  long polls_ = 0;
};

ros1::NodeInputs Command(double linear, double angular) {
  ros1::NodeInputs in;
  in.have_command = true;
  in.linear_x = linear;
  in.angular_z = angular;
  return in;
}

LiveRobotOptions Options(double seconds) {
  LiveRobotOptions options;
  options.world = "calibration_hall";
  options.rate = 0.0;  // as fast as possible: a test never waits for the wall clock
  options.max_duration_s = seconds;
  return options;
}

constexpr double kTickM = 2.0 * M_PI * 0.033 / 4096.0;

TEST(LiveRobotTest, DrivesAsCommandedAndPublishesEveryTopicInSimulatedTime) {
  RecordingSink sink;
  // 0.1 m/s from t = 0.5 s to 2.5 s, then exactly zero.
  ScriptedInputs inputs([](double t) {
    if (std::abs(t - 0.5) < 1e-9) return Command(0.1, 0.0);
    if (std::abs(t - 2.5) < 1e-9) return Command(0.0, 0.0);
    return ros1::NodeInputs{};
  });
  std::ostringstream log;
  const LiveRobotSummary summary = RunLiveRobot(Options(4.0), sink, inputs, nullptr, log);
  EXPECT_NEAR(summary.duration_s, 4.0, 1e-9);
  EXPECT_EQ(summary.commands, 2);
  // 30 Hz encoders, 5 Hz LiDAR, /clock at 100 Hz from 0 to 4 s, the latched two at the start.
  EXPECT_EQ(summary.sensor_states, 120);
  ASSERT_EQ(sink.states.size(), 120u);
  EXPECT_EQ(sink.scans.size(), 20u);
  ASSERT_EQ(sink.clock.size(), 401u);
  for (std::size_t i = 0; i < sink.clock.size(); ++i) EXPECT_NEAR(sink.clock[i], 0.01 * i, 1e-9);
  EXPECT_EQ(sink.grids, std::vector<std::string>{"/map_truth"});
  EXPECT_EQ(sink.tf["/tf_static"].size(), 1u);
  for (std::size_t i = 0; i < sink.states.size(); ++i) {
    EXPECT_NEAR(sink.states[i].stamp_s, i / 30.0, 1e-9);  // from t = 0
    EXPECT_EQ(sink.states[i].seq, i);
  }
  // 2 s at 0.1 m/s: 0.2 m (less a few mm of the motors' ramp), both wheels alike.
  const State& end = sink.states.back();
  const double distance = 0.5 * (end.left + end.right) * kTickM;
  EXPECT_NEAR(distance, 0.2, 0.01);
  EXPECT_LE(std::abs(end.left - end.right), 0.01 * end.left);
  // /odom is the firmware's arithmetic on those ticks, /ground_truth/odom the truth near it.
  const Odom& odom = sink.odom["/odom"].back();
  EXPECT_EQ(odom.frame, "odom");
  EXPECT_NEAR(odom.pose.x, distance, 1e-3);
  const Odom& truth = sink.odom["/ground_truth/odom"].back();
  EXPECT_EQ(truth.frame, "world");
  const Odom& truth_start = sink.odom["/ground_truth/odom"].front();
  EXPECT_NEAR(std::hypot(truth.pose.x - truth_start.pose.x, truth.pose.y - truth_start.pose.y),
              distance, 0.01 * distance);
}

TEST(LiveRobotTest, ResetZeroesTheCountersAndTheOdometryAtTheNextSample) {
  RecordingSink sink;
  ScriptedInputs inputs([](double t) {
    if (std::abs(t) < 1e-9) return Command(0.15, 0.3);
    if (std::abs(t - 2.0) < 1e-9) {
      ros1::NodeInputs in = Command(0.0, 0.0);
      in.resets = 1;  // while still rolling: the counters restart from where the wheels are
      return in;
    }
    return ros1::NodeInputs{};
  });
  std::ostringstream log;
  const LiveRobotSummary summary = RunLiveRobot(Options(3.0), sink, inputs, nullptr, log);
  EXPECT_EQ(summary.resets, 1);
  std::size_t first_after = 0;
  while (sink.states[first_after].stamp_s < 2.0) ++first_after;
  ASSERT_LT(first_after, sink.states.size());
  EXPECT_GT(sink.states[first_after - 1].left, 1000);
  EXPECT_EQ(sink.states[first_after].left, 0);
  EXPECT_EQ(sink.states[first_after].right, 0);
  const std::vector<Odom>& odom = sink.odom["/odom"];
  EXPECT_EQ(odom[first_after].pose.x, 0.0);
  EXPECT_EQ(odom[first_after].pose.yaw, 0.0);
  EXPECT_EQ(sink.joints[first_after].first, 0.0);
  // Rolling to rest after it: the counters count on from zero, and /odom with them.
  const State& end = sink.states.back();
  EXPECT_GT(end.left, 0);
  EXPECT_NEAR(odom.back().pose.x, 0.5 * (end.left + end.right) * kTickM, 2e-3);
}

TEST(LiveRobotTest, GazeboOdomIsTheTruthAndResetLeavesIt) {
  RecordingSink sink;
  ScriptedInputs inputs([](double t) {
    if (std::abs(t) < 1e-9) return Command(0.1, 0.5);
    ros1::NodeInputs in;
    in.resets = std::abs(t - 1.0) < 1e-9 ? 1 : 0;
    return in;
  });
  LiveRobotOptions options = Options(2.0);
  options.odom = OdomSource::kGazebo;
  std::ostringstream log;
  RunLiveRobot(options, sink, inputs, nullptr, log);
  const std::vector<Odom>& odom = sink.odom["/odom"];
  const std::vector<Odom>& truth = sink.odom["/ground_truth/odom"];
  ASSERT_EQ(odom.size(), truth.size());
  for (std::size_t i = 0; i < odom.size(); ++i) {
    EXPECT_EQ(odom[i].stamp_s, truth[i].stamp_s);
    EXPECT_EQ(odom[i].pose.x, truth[i].pose.x);
    EXPECT_EQ(odom[i].pose.yaw, truth[i].pose.yaw);
  }
}

TEST(LiveRobotTest, BadInputIsRefusedBeforeAnythingIsSent) {
  RecordingSink sink;
  ScriptedInputs inputs([](double) { return ros1::NodeInputs{}; });
  std::ostringstream log;
  LiveRobotOptions options = Options(1.0);
  options.world = "no_such_world";
  EXPECT_THROW(RunLiveRobot(options, sink, inputs, nullptr, log), base::InputError);
  options = Options(1.0);
  options.rate = std::numeric_limits<double>::infinity();
  EXPECT_THROW(RunLiveRobot(options, sink, inputs, nullptr, log), base::InputError);
  EXPECT_TRUE(sink.clock.empty());
  EXPECT_TRUE(sink.grids.empty());
}

TEST(LiveRobotTest, ACancelStopsItAtAWholeStepAfterItsSummary) {
  RecordingSink sink;
  CancelToken cancel;
  ScriptedInputs inputs([&](double t) {
    if (t >= 1.0) cancel.Cancel();
    return ros1::NodeInputs{};
  });
  std::ostringstream log;
  EXPECT_THROW(RunLiveRobot(Options(0.0), sink, inputs, &cancel, log), Cancelled);
  EXPECT_NE(log.str().find("ran 1.0"), std::string::npos) << log.str();
}

TEST(FirmwareTopicsTest, CountersWrapAsInt32AndResetOffsetsThem) {
  RecordingSink sink;
  sim::RobotSpec robot;
  robot.encoder.ticks_per_rev = 4096;
  FirmwareTopics firmware(sink, robot, {});
  const std::int32_t top = std::numeric_limits<std::int32_t>::max();
  firmware.Publish({0.0, top - 10, -5}, {});
  firmware.Publish({0.1, std::numeric_limits<std::int32_t>::min() + 9, -25}, {});  // +20, -20
  ASSERT_EQ(sink.states.size(), 2u);
  EXPECT_EQ(sink.states[1].left, std::numeric_limits<std::int32_t>::min() + 9);
  // The joint angle counts through the wrap: 20 ticks of 2 pi / 4096.
  EXPECT_NEAR(sink.joints[1].first, 20 * 2 * M_PI / 4096, 1e-12);
  EXPECT_NEAR(sink.joints[1].second, -20 * 2 * M_PI / 4096, 1e-12);
  firmware.Reset({0.2, std::numeric_limits<std::int32_t>::min() + 9, -25});
  firmware.Publish({0.2, std::numeric_limits<std::int32_t>::min() + 9, -25}, {});
  firmware.Publish({0.3, std::numeric_limits<std::int32_t>::min() + 19, -30}, {});
  EXPECT_EQ(sink.states[2].left, 0);
  EXPECT_EQ(sink.states[2].right, 0);
  EXPECT_EQ(sink.states[3].left, 10);
  EXPECT_EQ(sink.states[3].right, -5);
  EXPECT_NEAR(sink.joints[3].first, 10 * 2 * M_PI / 4096, 1e-12);
}

TEST(FirmwareTopicsTest, DroppedSamplesStillCountTheirTicks) {
  RecordingSink sink;
  sim::RobotSpec robot;
  FirmwareTiming timing;
  timing.drop_rate = 0.5;
  timing.seed = 7;
  FirmwareTopics firmware(sink, robot, timing);
  for (int i = 0; i <= 100; ++i) firmware.Publish({i / 30.0, 10 * i, -10 * i}, {});
  EXPECT_EQ(firmware.published() + firmware.dropped(), 101);
  EXPECT_GT(firmware.dropped(), 30);
  ASSERT_FALSE(sink.states.empty());
  // Whatever was dropped, the last published counter and joint angle are the cumulative ones.
  const State& last = sink.states.back();
  EXPECT_NEAR(sink.joints.back().first, last.left * 2 * M_PI / robot.encoder.ticks_per_rev, 1e-9);
}

}  // namespace
}  // namespace odolab::tools

// Tests for sim/sensors.h, sim/sensor.h and sim/step_events.h: the sensor seam.
#include "sim/sensors.h"

#include <gtest/gtest.h>

#include "sim/encoder_sensor.h"
#include "sim/gyro_sensor.h"
#include "sim/lidar_sensor.h"
#include "sim/simulator.h"
#include "sim/truth_sensor.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// A sensor written in a test, as a user would add one: an odometer of the true path length,
// emitting its own message type every 20 steps (10 Hz at the default 5 ms).
struct PathLength {
  double stamp_s = 0.0;
  double metres = 0.0;
};
class Odometer : public Sensor {
 public:
  void Step(const StepMotion& motion, StepEvents& events) override {
    metres_ += std::hypot(motion.pose1.x_m - motion.pose0.x_m, motion.pose1.y_m - motion.pose0.y_m);
    if (++steps_ % 20 != 0) return;
    message_ = {motion.t1_s, metres_};
    events.Put(message_);
  }

 private:
  double metres_ = 0.0;
  int steps_ = 0;
  PathLength message_;
};

std::shared_ptr<const Model> Empty() {
  return CompileModel(LoadWorldSpec(odolab::testing::ShippedWorld("empty")),
                      LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi")));
}

TEST(SensorsTest, TheRobotsSensorsEmitInTheirOrder) {
  Simulator sim(Empty(), SimOptions{}, 1);
  int encoder = 0, truth = 0, lidar = 0, gyro = 0;
  while (sim.time_s() < 1.0 - 1e-9) {
    const StepEvents& events = sim.Step({0.1, 0.0});
    // The gyro (every step at 200 Hz but the first), then the encoder, then truth (at the same
    // instant), then a completed revolution.
    const int gyro_first = events.Get<GyroReading>() != nullptr ? 1 : 0;
    int position = 0;
    for (const StepEvents::Entry& e : events.entries()) {
      if (e.type == MessageTypeOf<GyroReading>()) {
        EXPECT_EQ(position, 0);
      }
      if (e.type == MessageTypeOf<base::EncoderSample>()) {
        EXPECT_EQ(position, gyro_first);
      }
      if (e.type == MessageTypeOf<TruthSample>()) {
        EXPECT_EQ(position, gyro_first + 1);
      }
      ++position;
    }
    gyro += gyro_first;
    encoder += events.Get<base::EncoderSample>() != nullptr;
    truth += events.Get<TruthSample>() != nullptr;
    lidar += events.Get<LidarRevolution>() != nullptr;
  }
  EXPECT_EQ(encoder, 30);  // 30 Hz
  EXPECT_EQ(truth, 30);
  EXPECT_EQ(lidar, 5);   // 5 revolutions a second
  EXPECT_EQ(gyro, 199);  // 200 Hz, less the starting instant
}

TEST(SensorsTest, ANewSensorNeedsNoChangeToTheSimulatorOrItsConsumers) {
  Simulator sim(Empty(), SimOptions{}, 1);
  sim.AddSensor(std::make_unique<Odometer>());
  Subscribers subscribers;
  std::vector<PathLength> readings;
  int encoder_samples = 0;
  subscribers.On<PathLength>([&](const PathLength& p) { readings.push_back(p); });
  subscribers.On<base::EncoderSample>([&](const base::EncoderSample&) { ++encoder_samples; });
  while (sim.time_s() < 2.0 - 1e-9) {
    for (const StepEvents::Entry& e : sim.Step({0.2, 0.0}).entries()) subscribers.Deliver(e);
  }
  ASSERT_EQ(readings.size(), 20u);
  EXPECT_EQ(encoder_samples, 60);  // the robot's own sensors go on as before
  for (std::size_t i = 1; i < readings.size(); ++i) {
    EXPECT_GT(readings[i].metres, readings[i - 1].metres);
  }
  // Driven straight from the spawn, the path is the displacement: longer by the microns the
  // servos' speed noise bends it, never shorter.
  const base::Pose2 spawn = sim.world().spawn;
  const double displacement = std::hypot(sim.pose().x_m - spawn.x_m, sim.pose().y_m - spawn.y_m);
  EXPECT_GE(readings.back().metres, displacement - 1e-12);
  EXPECT_NEAR(readings.back().metres, displacement, 1e-5);
  EXPECT_GT(readings.back().metres, 0.3);
}

TEST(StepEventsTest, GetFindsOnlyItsOwnType) {
  StepEvents events;
  const base::EncoderSample sample{1.0, 3, 4};
  const TruthSample truth{1.0, {1.0, 2.0, 0.5}};
  events.Put(sample);
  events.Put(truth);
  ASSERT_NE(events.Get<base::EncoderSample>(), nullptr);
  EXPECT_EQ(events.Get<base::EncoderSample>()->right_ticks, 4);
  EXPECT_EQ(events.Get<TruthSample>()->pose.y_m, 2.0);
  EXPECT_EQ(events.Get<LidarRevolution>(), nullptr);
  events.Clear();
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(events.Get<TruthSample>(), nullptr);
}

TEST(EncoderTicksTest, WholeTicksOfTheTrueRotationWrapAround) {
  EXPECT_EQ(EncoderTicks(2.0 * M_PI, 0, 4096), 4096);
  EXPECT_EQ(EncoderTicks(-1e-9, 0, 4096), -1);  // floor: a hair backwards is the tick before
  EXPECT_EQ(EncoderTicks(2.0 * M_PI / 4096, 2147483647, 4096), -2147483647 - 1);
}

}  // namespace
}  // namespace odolab::sim

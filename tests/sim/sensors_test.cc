// Tests for sim/sensors.h, sim/sensor.h and sim/step_events.h: the sensor seam.
#include "sim/sensors.h"

#include <gtest/gtest.h>

#include "sim/encoder_sensor.h"
#include "sim/gyro_sensor.h"
#include "sim/lidar.h"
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

// The LiDAR sensor turns each beam's heading from the step's (one sine and cosine a step, not a
// beam): its scans are what the plain model gives, beam by beam at the interpolated pose with
// its own cosine and sine, on a run that turns hard among turtlebot3_world's pillars.
TEST(SensorsTest, TheLidarsTurnedHeadingsGiveThePlainModelsScans) {
  const std::shared_ptr<const Model> model =
      CompileModel(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world")),
                   LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi")));
  LidarSensor sensor(*model, 7);
  const Lidar plain(model->robot.lidar, *model->ray_caster);
  Rng plain_rng(7, "lidar");
  std::vector<float> expected;  // every beam fired, in order
  const double dt = 0.005;
  const double time_increment = model->robot.lidar.time_increment();
  std::int64_t beam_index = 0;
  int revolutions = 0, equal = 0, compared = 0;
  base::Pose2 pose{-1.9, -0.4, 0.3};
  StepEvents events;
  for (int step = 0; step < 4000; ++step) {
    StepMotion motion;
    motion.t0_s = step * dt;
    motion.t1_s = (step + 1) * dt;
    motion.dt_s = dt;
    motion.pose0 = pose;
    const double yaw_rate = 1.8 * std::sin(0.01 * step);  // up to the Burger's 2.84 rad/s
    pose = {pose.x_m + 0.2 * dt * std::cos(pose.yaw_rad),
            pose.y_m + 0.2 * dt * std::sin(pose.yaw_rad),
            base::WrapAngle(pose.yaw_rad + yaw_rate * dt)};
    if (std::abs(pose.x_m) > 1.5 || std::abs(pose.y_m) > 1.5) pose.yaw_rad += 2.0;  // a hard turn
    motion.pose1 = pose;
    for (;; ++beam_index) {
      const double fire = beam_index * time_increment;
      if (fire >= motion.t1_s) break;
      const base::Pose2 then = base::Interpolate(motion.pose0, motion.pose1,
                                                 (fire - motion.t0_s) / (motion.t1_s - motion.t0_s),
                                                 /*wrap=*/false);
      const int beam = static_cast<int>(beam_index % model->robot.lidar.beams);
      expected.push_back(plain.MeasureBeam(beam, then, plain_rng));
    }
    events.Clear();
    sensor.Step(motion, events);
    if (const LidarRevolution* revolution = events.Get<LidarRevolution>()) {
      const int beams = model->robot.lidar.beams;
      for (int i = 0; i < beams; ++i) {
        const float got = revolution->scan->ranges_m[i];
        const float want = expected[static_cast<std::size_t>(revolutions) * beams + i];
        ++compared;
        if (got == want || (std::isinf(got) && std::isinf(want))) {
          ++equal;
        } else {
          // A heading an ulp apart may move a range across a float's rounding: one ulp at most.
          ASSERT_LE(std::abs(got - want), std::nextafter(want, INFINITY) - want)
              << "revolution " << revolutions << " beam " << i;
        }
      }
      ++revolutions;
    }
  }
  EXPECT_EQ(revolutions, 100);
  EXPECT_GE(equal, compared - 3);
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

// Tests for sim/gyro_sensor.h and the robot file's `imu:`: the samples at their exact instants
// integrate to the true heading change (closed form), and the bias and the white noise have their
// stated statistics; the simulator delivers the gyro before the step's encoder sample.
#include "sim/gyro_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "mapper/base/input_error.h"
#include "sim/robot_spec.h"
#include "sim/simulator.h"
#include "sim/world_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// The robot turning at a changing rate, yaw(t) = 3 sin(t) (through +-pi, so the heading wraps),
// in 5 ms steps, into 'sensor' for 'seconds'; calls 'check' with each reading.
template <typename Check>
int Turn(GyroSensor& sensor, double seconds, Check check) {
  const double dt = 0.005;
  const auto yaw = [](double t) { return 3.0 * std::sin(t); };
  int samples = 0;
  for (int k = 0; k * dt < seconds - 1e-12; ++k) {
    StepMotion motion;
    motion.t0_s = k * dt;
    motion.t1_s = (k + 1) * dt;
    motion.dt_s = dt;
    motion.pose0 = {0.0, 0.0, base::WrapAngle(yaw(motion.t0_s))};
    motion.pose1 = {0.0, 0.0, base::WrapAngle(yaw(motion.t1_s))};
    StepEvents events;
    sensor.Step(motion, events);
    if (const GyroReading* r = events.Get<GyroReading>()) {
      check(*r);
      ++samples;
    }
  }
  return samples;
}

TEST(GyroSensorTest, NoiseFreeSamplesIntegrateToTheTrueHeadingChange) {
  ImuSpec imu;
  imu.rate_hz = 200.0;
  imu.gyro_noise_density = 0.0;
  imu.gyro_bias_stddev = 0.0;
  GyroSensor sensor(imu, 1);
  double integral = 0.0, last = 0.0;
  const int samples = Turn(sensor, 10.0, [&](const GyroReading& r) {
    EXPECT_EQ(r.sample.yaw_rate_radps, r.true_yaw_rate_radps);
    integral += r.sample.yaw_rate_radps * (r.sample.stamp_s - last);
    last = r.sample.stamp_s;
  });
  // The first instant (t = 0) only starts the integral: 10 s at 200 Hz less the step at 10 s.
  EXPECT_EQ(samples, 1999);
  EXPECT_NEAR(last, 1999 / 200.0, 1e-12);
  // The heading turned by 3 sin(t) unwrapped (it passed +-pi several times).
  EXPECT_NEAR(integral, 3.0 * std::sin(last), 1e-9);
}

TEST(GyroSensorTest, BiasAndNoiseHaveTheirStatedStatistics) {
  ImuSpec imu;  // the MPU-9250's: 1.745e-4 rad/s/sqrt(Hz) at 200 Hz, bias 3.5e-4 rad/s
  GyroSensor sensor(imu, 7);
  double sum = 0.0, sum2 = 0.0;
  const int n = Turn(sensor, 200.0, [&](const GyroReading& r) {
    const double e = r.sample.yaw_rate_radps - r.true_yaw_rate_radps;
    sum += e;
    sum2 += e * e;
  });
  const double sigma = imu.gyro_noise_density * std::sqrt(imu.rate_hz);  // per sample
  const double mean = sum / n;
  EXPECT_NEAR(mean, sensor.bias_radps(), 5.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), sigma, 0.02 * sigma);
  // The bias is drawn once a run, from N(0, gyro_bias_stddev^2).
  double b = 0.0, b2 = 0.0;
  const int runs = 4000;
  for (int seed = 0; seed < runs; ++seed) {
    const double bias = GyroSensor(imu, seed).bias_radps();
    b += bias;
    b2 += bias * bias;
  }
  EXPECT_NEAR(b / runs, 0.0, 5.0 * imu.gyro_bias_stddev / std::sqrt(runs));
  EXPECT_NEAR(std::sqrt(b2 / runs), imu.gyro_bias_stddev, 0.05 * imu.gyro_bias_stddev);
}

TEST(GyroSensorTest, TheSimulatorDeliversTheGyroFirst) {
  Simulator sim(CompileModel(LoadWorldSpec(odolab::testing::ShippedWorld("empty")),
                             LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi"))),
                SimOptions{}, 1);
  int gyro = 0;
  double turned = 0.0, last = 0.0;
  while (sim.time_s() < 2.0 - 1e-9) {
    const StepEvents& events = sim.Step({0.0, 1.0});
    if (const GyroReading* r = events.Get<GyroReading>()) {
      EXPECT_EQ(events.entries().front().type, MessageTypeOf<GyroReading>());
      turned += r->true_yaw_rate_radps * (r->sample.stamp_s - last);
      last = r->sample.stamp_s;
      ++gyro;
    }
  }
  EXPECT_EQ(gyro, 399);  // 200 Hz for 2 s, less the starting instant
  // The true rates integrate to the heading the simulator reports at the last sample's step.
  EXPECT_NEAR(base::WrapAngle(turned - sim.pose().yaw_rad), 0.0, 0.01);
}

TEST(GyroSensorTest, TheRobotFilesImuIsReadAndChecked) {
  const RobotSpec robot = LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi"));
  EXPECT_EQ(robot.imu.rate_hz, 200.0);
  EXPECT_NEAR(robot.imu.gyro_noise_density, 0.01 * std::numbers::pi / 180.0, 1e-6);
  const std::string base =
      "name: r\nwheel_radius_left: 0.033\nwheel_radius_right: 0.033\nwheel_separation: 0.287\n"
      "nominal: {wheel_radius: 0.033, wheel_separation: 0.287}\nmass: 1.5\nyaw_inertia: 0.01\n"
      "footprint: [[0, 0], [1, 0], [0, 1]]\n";
  EXPECT_EQ(ParseRobotSpec(base + "imu: {rate_hz: 100}\n", "r.yaml").imu.rate_hz, 100.0);
  for (const auto& [imu, key] :
       {std::pair{"imu: {rate_hz: 400}\n", "imu.rate_hz"},
        std::pair{"imu: {gyro_noise_density: -1}\n", "imu.gyro_noise_density"},
        std::pair{"imu: {gyro_bias: 0.1}\n", "imu.gyro_bias"}}) {
    try {
      ParseRobotSpec(base + imu, "r.yaml");
      ADD_FAILURE() << imu;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), "r.yaml");
      EXPECT_EQ(e.line(), 9) << imu;
      EXPECT_EQ(e.key(), key) << e.what();
    }
  }
}

}  // namespace
}  // namespace odolab::sim

// GyroSensor: the IMU's gyro about the vertical axis (sim/robot_spec.h ImuSpec). At each sample
// instant k / rate_hz it reports the true mean yaw rate since the previous sample (the heading's
// change over the period, so the samples integrate to the true heading exactly), plus the run's
// constant bias and white noise.
#ifndef ODOLAB_SIM_GYRO_SENSOR_H_
#define ODOLAB_SIM_GYRO_SENSOR_H_

#include <cstdint>

#include "mapper/base/messages.h"
#include "sim/rng.h"
#include "sim/sensor.h"

namespace odolab::sim {

// One gyro sample, with the truth the robot never has.
struct GyroReading {
  base::GyroSample sample;
  double true_yaw_rate_radps = 0.0;  // the true mean rate over the period
};

class GyroSensor : public Sensor {
 public:
  GyroSensor(const ImuSpec& imu, std::uint64_t seed);
  void Step(const StepMotion& motion, StepEvents& events) override;

  double bias_radps() const { return bias_radps_; }

 private:
  Rng rng_;
  SampleClock clock_;
  double bias_radps_;
  double sample_stddev_radps_;
  bool started_ = false;
  double last_time_s_ = 0.0;
  double last_yaw_rad_ = 0.0;
  GyroReading reading_;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_GYRO_SENSOR_H_

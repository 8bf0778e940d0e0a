#include "sim/gyro_sensor.h"

#include <cmath>

namespace odolab::sim {

GyroSensor::GyroSensor(const ImuSpec& imu, std::uint64_t seed)
    : rng_(seed, "gyro"),
      clock_(imu.rate_hz),
      bias_radps_(imu.gyro_bias_stddev * rng_.Normal()),
      sample_stddev_radps_(imu.gyro_noise_density * std::sqrt(imu.rate_hz)) {}

void GyroSensor::Step(const StepMotion& motion, StepEvents& events) {
  double time_s = 0.0, fraction = 0.0;
  if (!clock_.Due(motion, time_s, fraction)) return;
  const double yaw = base::Interpolate(motion.pose0, motion.pose1, fraction).yaw_rad;
  clock_.Advance();
  const double noise = rng_.Normal();  // drawn for every sample, the first too
  if (!started_) {  // the first instant only starts the integral: no period has elapsed
    started_ = true;
    last_time_s_ = time_s;
    last_yaw_rad_ = yaw;
    return;
  }
  const double period = time_s - last_time_s_;
  reading_.true_yaw_rate_radps = base::WrapAngle(yaw - last_yaw_rad_) / period;
  reading_.sample.stamp_s = time_s;
  reading_.sample.yaw_rate_radps =
      reading_.true_yaw_rate_radps + bias_radps_ + sample_stddev_radps_ * noise;
  last_time_s_ = time_s;
  last_yaw_rad_ = yaw;
  events.Put(reading_);
}

}  // namespace odolab::sim

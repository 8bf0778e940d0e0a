#include "sim/encoder_sensor.h"

#include <cmath>
#include <numbers>

namespace odolab::sim {

std::int32_t EncoderTicks(double angle_rad, std::int32_t initial, int ticks_per_rev) {
  const auto counted =
      static_cast<std::int64_t>(std::floor(angle_rad / (2.0 * std::numbers::pi) * ticks_per_rev));
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(initial) +
                                   static_cast<std::uint32_t>(counted));
}

EncoderSensor::EncoderSensor(const EncoderSpec& spec, std::int32_t initial_left,
                             std::int32_t initial_right)
    : spec_(spec),
      initial_left_(initial_left),
      initial_right_(initial_right),
      clock_(spec.rate_hz) {}

void EncoderSensor::Step(const StepMotion& motion, StepEvents& events) {
  double sample_time, f;
  if (!clock_.Due(motion, sample_time, f)) return;
  const auto angle = [&](int w) {
    return motion.wheel_angle0_rad[w] +
           f * (motion.wheel_angle1_rad[w] - motion.wheel_angle0_rad[w]);
  };
  sample_ = {sample_time, EncoderTicks(angle(0), initial_left_, spec_.ticks_per_rev),
             EncoderTicks(angle(1), initial_right_, spec_.ticks_per_rev)};
  events.Put(sample_);
  clock_.Advance();
}

}  // namespace odolab::sim

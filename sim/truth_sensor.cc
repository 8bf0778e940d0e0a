#include "sim/truth_sensor.h"

namespace odolab::sim {

void TruthSensor::Step(const StepMotion& motion, StepEvents& events) {
  const double sample_time = next_sample_time_s_;
  if (sample_time >= motion.t1_s) return;
  const double f = (sample_time - motion.t0_s) / motion.dt_s;
  sample_ = {sample_time, base::Interpolate(motion.pose0, motion.pose1, f)};
  events.Put(sample_);
  ++next_sample_;
  next_sample_time_s_ = static_cast<double>(next_sample_) / rate_hz_;
}

}  // namespace odolab::sim

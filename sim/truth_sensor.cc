#include "sim/truth_sensor.h"

namespace odolab::sim {

void TruthSensor::Step(const StepMotion& motion, StepEvents& events) {
  double sample_time, f;
  if (!clock_.Due(motion, sample_time, f)) return;
  sample_ = {sample_time, base::Interpolate(motion.pose0, motion.pose1, f)};
  events.Put(sample_);
  clock_.Advance();
}

}  // namespace odolab::sim

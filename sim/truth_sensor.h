// TruthSensor: the ground-truth record for evaluation (no real robot has it): the true
// base_link pose sampled with the encoders (robot.encoder.rate_hz, the same exact instants),
// interpolated within the step. Emits TruthSample.
#ifndef ODOLAB_SIM_TRUTH_SENSOR_H_
#define ODOLAB_SIM_TRUTH_SENSOR_H_

#include <cstdint>

#include "mapper/base/pose2.h"
#include "sim/sensor.h"

namespace odolab::sim {

struct TruthSample {
  double stamp_s = 0.0;
  base::Pose2 pose;  // true base_link pose in the world
};

class TruthSensor : public Sensor {
 public:
  explicit TruthSensor(double rate_hz) : clock_(rate_hz) {}
  void Step(const StepMotion& motion, StepEvents& events) override;

 private:
  SampleClock clock_;
  TruthSample sample_;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_TRUTH_SENSOR_H_

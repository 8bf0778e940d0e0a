// Sensor: one instrument on the simulated robot. Each step the Simulator hands every sensor the
// step's interval and the true motion over it; a sensor emits what it measured in that interval
// (at its own rate, at exact times) into the step's events. The sensors of a robot are a list
// (sim/sensors.h): adding one (an IMU, a range beacon, a bumper) is a new file pair and one line
// there, with no change to the Simulator or to any consumer.
#ifndef ODOLAB_SIM_SENSOR_H_
#define ODOLAB_SIM_SENSOR_H_

#include <array>
#include <cstdint>

#include "mapper/base/pose2.h"
#include "sim/model.h"
#include "sim/step_events.h"

namespace odolab::sim {

// The true motion over one step [t0, t1): what a sensor may measure.
struct StepMotion {
  double t0_s = 0.0;
  double t1_s = 0.0;
  double dt_s = 0.0;                         // the step, SimOptions::dt_s (t1 - t0 up to rounding)
  base::Pose2 pose0;                         // true base_link pose at t0 (heading wrapped)
  base::Pose2 pose1;                         // at t1
  std::array<double, 2> wheel_angle0_rad{};  // true wheel rotation since the start (left, right)
  std::array<double, 2> wheel_angle1_rad{};
};

// The exact sample instants k / rate_hz of a sensor sampled at a fixed rate (one at most per
// step: rates are below 1 / dt).
class SampleClock {
 public:
  explicit SampleClock(double rate_hz) : rate_hz_(rate_hz) {}
  // Returns true if the next sample falls in 'motion' ([t0, t1)), with its time and its
  // fraction of the step; the caller takes the sample, then calls Advance.
  bool Due(const StepMotion& motion, double& time_s, double& fraction) const {
    if (next_time_s_ >= motion.t1_s) return false;
    time_s = next_time_s_;
    fraction = (next_time_s_ - motion.t0_s) / motion.dt_s;
    return true;
  }
  void Advance() { next_time_s_ = static_cast<double>(++next_) / rate_hz_; }

 private:
  double rate_hz_;
  std::int64_t next_ = 0;
  double next_time_s_ = 0.0;  // next_ / rate_hz_, kept (one division per sample)
};

class Sensor {
 public:
  virtual ~Sensor() = default;
  // Emits into 'events' what the sensor measured during 'motion' (messages it owns, valid until
  // its next Step).
  virtual void Step(const StepMotion& motion, StepEvents& events) = 0;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_SENSOR_H_

// SimOptions: how a run is simulated (not what is simulated: that is the Model).
#ifndef ODOLAB_SIM_SIM_OPTIONS_H_
#define ODOLAB_SIM_SIM_OPTIONS_H_

#include <cstdint>

namespace odolab::sim {

struct SimOptions {
  double dt_s = 0.005;            // physics step; the contact solve is implicit, so any dt works
  double control_rate_hz = 30.0;  // CONTROL_MOTOR_SPEED_FREQUENCY of the TurtleBot3 firmware
  bool lidar_enabled = true;      // calibration runs switch it off for speed
  bool imu_enabled = true;        // the gyro (200 Hz: dt at most 5 ms while it is on); likewise
  std::int32_t initial_left_ticks = 0;  // where the encoder counters start
  std::int32_t initial_right_ticks = 0;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_SIM_OPTIONS_H_

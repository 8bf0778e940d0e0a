// The robot's sensors, in the order their messages appear in a step's events. This list is the
// one place a new sensor is registered.
#ifndef ODOLAB_SIM_SENSORS_H_
#define ODOLAB_SIM_SENSORS_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/sensor.h"
#include "sim/sim_options.h"

namespace odolab::sim {

// Returns the sensors of the robot of 'model': the gyro (if options.imu_enabled), the wheel
// encoders, the ground-truth record and,
// if options.lidar_enabled, the LiDAR, and the range beacons if the world has anchors; each draws
// its noise from its own stream of 'seed'.
std::vector<std::unique_ptr<Sensor>> MakeSensors(const Model& model, const SimOptions& options,
                                                 std::uint64_t seed);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_SENSORS_H_

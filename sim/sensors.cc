#include "sim/sensors.h"

#include "sim/beacon_sensor.h"
#include "sim/encoder_sensor.h"
#include "sim/gyro_sensor.h"
#include "sim/lidar_sensor.h"
#include "sim/truth_sensor.h"

namespace odolab::sim {

std::vector<std::unique_ptr<Sensor>> MakeSensors(const Model& model, const SimOptions& options,
                                                 std::uint64_t seed) {
  std::vector<std::unique_ptr<Sensor>> sensors;
  // The gyro first: a step's gyro sample reaches a consumer before the step's odometry, so an
  // odometry sample finds every gyro sample up to its stamp already delivered.
  if (options.imu_enabled) sensors.push_back(std::make_unique<GyroSensor>(model.robot.imu, seed));
  sensors.push_back(std::make_unique<EncoderSensor>(model.robot.encoder, options.initial_left_ticks,
                                                    options.initial_right_ticks,
                                                    EncoderPhase(model.robot.encoder, seed)));
  sensors.push_back(std::make_unique<TruthSensor>(model.robot.encoder.rate_hz));
  if (options.lidar_enabled) sensors.push_back(std::make_unique<LidarSensor>(model, seed));
  if (!model.world.beacons.anchors.empty()) {
    sensors.push_back(std::make_unique<BeaconSensor>(model, seed));
  }
  return sensors;
}

}  // namespace odolab::sim

// LidarSensor: the rotating LiDAR (360 beams per revolution at 5 Hz for the LDS-01). Each beam
// fires at its own time from the pose the robot has then (interpolated within the step), so a
// moving robot's scan is skewed as a real one is. Emits LidarRevolution when a revolution
// completes.
#ifndef ODOLAB_SIM_LIDAR_SENSOR_H_
#define ODOLAB_SIM_LIDAR_SENSOR_H_

#include <cstdint>

#include "mapper/base/messages.h"
#include "sim/lidar.h"
#include "sim/rng.h"
#include "sim/sensor.h"

namespace odolab::sim {

struct LidarRevolution {
  const base::LaserScan* scan = nullptr;  // valid until the next revolution completes
  base::Pose2 true_start_pose;            // true base_link pose when its first beam fired
};

class LidarSensor : public Sensor {
 public:
  // Draws its noise from the "lidar" stream of 'seed'. 'model' must outlive the sensor.
  LidarSensor(const Model& model, std::uint64_t seed);
  void Step(const StepMotion& motion, StepEvents& events) override;

 private:
  Lidar lidar_;
  Rng rng_;
  std::int64_t next_beam_ = 0;  // index over all beams ever fired
  int beam_ = 0;                // next_beam_ % beams, its beam in the revolution
  // Double buffer: one revolution being filled, one completed.
  base::LaserScan filling_;
  base::LaserScan completed_;
  base::Pose2 filling_start_pose_;
  LidarRevolution revolution_;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_LIDAR_SENSOR_H_

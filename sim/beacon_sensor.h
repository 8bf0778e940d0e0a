// BeaconSensor: range beacons (UWB indoor positioning) as a sensor of the robot. At each sample
// instant k / rate (the world's beacons.rate) it ranges every anchor of the world's `beacons:`
// from base_link's true position at that instant (interpolated within the step), as the
// BeaconModel says (sim/world_spec.h): Gaussian noise, a positive exponential bias and more
// dropouts where a solid blocks the straight line (non-line-of-sight, tested with the LiDAR's
// ray caster), nothing beyond the maximum range. Its draws come from its own stream ("beacons"),
// so adding beacons to a world changes no other sensor's numbers.
#ifndef ODOLAB_SIM_BEACON_SENSOR_H_
#define ODOLAB_SIM_BEACON_SENSOR_H_

#include <cstdint>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/rng.h"
#include "sim/sensor.h"

namespace odolab::sim {

// One anchor's reading at one instant.
struct BeaconReading {
  int anchor = 0;        // index into WorldSpec::beacons.anchors
  bool valid = false;    // false: a dropout, or the anchor beyond the maximum range
  double range_m = 0.0;  // the measured range (valid readings)
  // Truth, for scoring and analysis only (an estimator uses range_m): the true distance and
  // whether the straight line to the anchor was clear.
  double true_range_m = 0.0;
  bool line_of_sight = true;
};

// Every anchor ranged at one sample instant, in anchor order.
struct BeaconRanges {
  double stamp_s = 0.0;
  std::vector<BeaconReading> readings;
};

class BeaconSensor : public Sensor {
 public:
  // The world of 'model' must have at least one anchor.
  BeaconSensor(const Model& model, std::uint64_t seed);
  void Step(const StepMotion& motion, StepEvents& events) override;

  // One reading of anchor 'anchor' from 'position' (world frame), drawing from 'rng'.
  static BeaconReading Measure(const Model& model, int anchor, const Vec2& position, Rng& rng);

 private:
  const Model& model_;
  Rng rng_;
  SampleClock clock_;
  BeaconRanges ranges_;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_BEACON_SENSOR_H_

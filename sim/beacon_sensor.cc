#include "sim/beacon_sensor.h"

#include <cmath>

namespace odolab::sim {

BeaconSensor::BeaconSensor(const Model& model, std::uint64_t seed)
    : model_(model), rng_(seed, "beacons"), clock_(model.world.beacons.model.rate_hz) {}

BeaconReading BeaconSensor::Measure(const Model& model, int anchor, const Vec2& position,
                                    Rng& rng) {
  const BeaconModel& m = model.world.beacons.model;
  const Vec2 to_anchor = model.world.beacons.anchors[anchor].position - position;
  BeaconReading reading;
  reading.anchor = anchor;
  reading.true_range_m = to_anchor.norm();
  if (reading.true_range_m > 0.0) {
    // Blocked if the first solid along the line is nearer than the anchor (an anchor on a
    // wall's face is seen: a millimetre of slack).
    const double first_solid =
        model.ray_caster->Cast(position, to_anchor / reading.true_range_m, reading.true_range_m);
    reading.line_of_sight =
        !(first_solid < reading.true_range_m - 1e-3) && !model.ray_caster->IsInsideSolid(position);
  }
  // The same draws whatever the outcome, so one reading's fate never shifts the next's numbers.
  const double noise = rng.Normal();
  const double drop = rng.Uniform();
  const double bias = -std::log1p(-rng.Uniform()) * m.nlos_bias_m;  // exponential, mean nlos_bias
  if (reading.true_range_m > m.max_range_m) return reading;
  if (drop < (reading.line_of_sight ? m.dropout : m.nlos_dropout)) return reading;
  reading.valid = true;
  reading.range_m = std::max(
      0.0, reading.true_range_m + m.noise_stddev_m * noise + (reading.line_of_sight ? 0.0 : bias));
  return reading;
}

void BeaconSensor::Step(const StepMotion& motion, StepEvents& events) {
  double time_s = 0.0, fraction = 0.0;
  if (!clock_.Due(motion, time_s, fraction)) return;
  const base::Pose2 pose = base::Interpolate(motion.pose0, motion.pose1, fraction);
  const Vec2 position(pose.x_m, pose.y_m);
  ranges_.stamp_s = time_s;
  ranges_.readings.clear();
  for (int a = 0; a < static_cast<int>(model_.world.beacons.anchors.size()); ++a) {
    ranges_.readings.push_back(Measure(model_, a, position, rng_));
  }
  clock_.Advance();
  events.Put(ranges_);
}

}  // namespace odolab::sim

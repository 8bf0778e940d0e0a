#include "tools/lab/recording_map.h"

#include <limits>
#include <vector>

#include "mapper/base/input_error.h"
#include "sim/beacon_sensor.h"
#include "sim/model.h"
#include "tools/lab/run_maps.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {
namespace {

// The rows of beacons.csv as the samples a live run delivers: one per stamp, its readings in
// anchor index order (the anchors resolved against 'model's world).
std::vector<sim::BeaconRanges> BeaconSamples(const Recording& recording, const sim::Model& model) {
  const std::vector<sim::Beacon>& anchors = model.world.beacons.anchors;
  std::vector<sim::BeaconRanges> samples;
  for (const RecordedRange& row : recording.beacons) {
    int index = -1;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
      if (anchors[i].id == row.anchor) index = static_cast<int>(i);
    }
    if (index < 0) {
      std::string known;
      for (const sim::Beacon& a : anchors) known += (known.empty() ? "" : ", ") + a.id;
      throw base::InputError(recording.beacons_path, row.line, "anchor",
                             "the world '" + model.world.name + "' has no anchor '" + row.anchor +
                                 "' (" + (known.empty() ? "it has none" : "it has " + known) + ")");
    }
    if (samples.empty() || samples.back().stamp_s != row.stamp_s) {
      samples.push_back({row.stamp_s, {}});
    }
    std::vector<sim::BeaconReading>& readings = samples.back().readings;
    for (const sim::BeaconReading& r : readings) {
      if (r.anchor == index) {
        throw base::InputError(
            recording.beacons_path, row.line, "anchor",
            "anchor '" + row.anchor + "' ranged twice at t_s " + std::to_string(row.stamp_s));
      }
    }
    sim::BeaconReading reading;
    reading.anchor = index;
    reading.valid = row.range_m.has_value();
    reading.range_m = row.range_m.value_or(0.0);
    readings.push_back(reading);
  }
  return samples;
}

}  // namespace

MappingRunResult MapRecording(const Recording& recording, const MappingRunOptions& options) {
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  MappingRunResult result;
  result.model = sim::CompileModel(setup.world, setup.robot);
  result.seed = setup.seed;
  result.odometry_path = recording.odometry;
  result.truth_path = recording.truth;
  const std::vector<sim::BeaconRanges> beacons = BeaconSamples(recording, *result.model);
  RunMaps maps(*result.model, options);
  // The estimators see the odometry in time order, up to the last beam of each scan first, and
  // each beacon sample after the odometry samples of its stamp and before the later ones (as
  // a live run's step delivers its encoders' odometry first).
  std::size_t fed = 0, fed_beacons = 0, fed_gyro = 0;
  const auto feed_beacons_before = [&](double stamp_s) {
    while (fed_beacons < beacons.size() && beacons[fed_beacons].stamp_s < stamp_s) {
      maps.OnBeacons(beacons[fed_beacons++]);
    }
  };
  const auto feed_until = [&](double stamp_s) {
    while (fed < recording.odometry.size() &&
           (fed == 0 || recording.odometry[fed - 1].stamp_s < stamp_s)) {
      feed_beacons_before(recording.odometry[fed].stamp_s);
      while (fed_gyro < recording.gyro.size() &&
             recording.gyro[fed_gyro].stamp_s <= recording.odometry[fed].stamp_s) {
        maps.OnGyro(recording.gyro[fed_gyro++]);
      }
      maps.OnOdometry(recording.odometry[fed].stamp_s, recording.odometry[fed].pose);
      ++fed;
    }
  };
  for (const base::LaserScan& scan : recording.scans) {
    feed_until(scan.stamp_s +
               scan.time_increment_s * (static_cast<double>(scan.ranges_m.size()) - 1));
    maps.Insert(scan, recording.odometry, recording.truth);
    if (!recording.truth.empty()) result.last_scan_pose = PoseAt(recording.truth, scan.stamp_s);
    result.last_scan = scan;
    ++result.scans;
  }
  feed_until(std::numeric_limits<double>::infinity());
  feed_beacons_before(std::numeric_limits<double>::infinity());
  if (!recording.odometry.empty()) {
    result.duration_s = recording.odometry.back().stamp_s - recording.odometry.front().stamp_s;
  }
  result.completed = true;
  maps.Finish(result);
  return result;
}

}  // namespace odolab::tools

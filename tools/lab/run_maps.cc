#include "tools/lab/run_maps.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include "mapper/base/input_error.h"
#include "sim/ground_truth_raster.h"
#include "tools/lab/run_loop.h"

namespace odolab::tools {
namespace {

// The scan inserter of 'options': its preset with its obstacle side.
mapper::ScanInserterOptions InserterOptions(const MappingRunOptions& options) {
  mapper::ScanInserterOptions inserter_options;
  try {
    inserter_options = mapper::ScanInserterOptions::Preset(options.preset);
  } catch (const std::invalid_argument& e) {
    throw base::InputError("preset", 0, "", e.what());
  }
  inserter_options.obstacle_side = options.obstacle_side;
  return inserter_options;
}

// The world's ground-truth raster at 'resolution_m', the grid the maps share.
base::OccupancyValues TruthGrid(const sim::Model& model, double resolution_m) {
  if (const double cells = sim::RasterCellCount(model.geometry, resolution_m);
      cells > sim::kMaxRasterCells) {
    throw base::InputError("resolution", 0, "",
                           std::to_string(resolution_m) + " m cells make " +
                               std::to_string(static_cast<long long>(cells)) +
                               " cells over this world; at most 25 M (use coarser cells)");
  }
  return sim::RasterValues(sim::RasterizeWorld(model.geometry, resolution_m,
                                               {model.world.spawn.x_m, model.world.spawn.y_m}));
}

sim::LidarSpec Exact(sim::LidarSpec spec) {
  spec.noise = sim::RangeNoise::kNone;
  spec.no_return = sim::NoReturn::kInfinity;
  return spec;
}

mapper::OccupancyGrid GridOn(const base::OccupancyValues& truth,
                             const mapper::ScanInserterOptions& inserter) {
  return mapper::OccupancyGrid(truth.width, truth.height, truth.resolution_m, truth.origin,
                               inserter.min_log_odds, inserter.max_log_odds);
}

// The estimators' set-up: the options' noise with the robot software's nominal wheels.
EstimatorOptions EstimatorSetup(const sim::Model& model, const MappingRunOptions& options) {
  EstimatorOptions setup = options.estimator;
  const mapper::OdometryOptions nominal = NominalOdometry(model.robot, options.integration);
  setup.ekf.wheel_separation_m = nominal.wheel_separation_m;
  setup.ekf.tick_m = 2.0 * std::numbers::pi * 0.5 *
                     (nominal.wheel_radius_left_m + nominal.wheel_radius_right_m) /
                     nominal.ticks_per_rev;
  return setup;
}

}  // namespace

RunMaps::RunMaps(const sim::Model& model, const MappingRunOptions& options)
    : truth_(TruthGrid(model, options.resolution_m)),
      deskew_(options.deskew),
      lidar_(model.robot.lidar, *model.ray_caster),
      exact_(Exact(model.robot.lidar), *model.ray_caster),
      by_odometry_(GridOn(truth_, InserterOptions(options))),
      by_truth_(by_odometry_),
      seen_(by_odometry_),
      odometry_inserter_(InserterOptions(options)),
      truth_inserter_(InserterOptions(options)),
      seen_inserter_(mapper::ScanInserterOptions::Default()),
      model_(model),
      sources_(options.estimators),
      estimator_options_(EstimatorSetup(model, options)) {
  for (const MapPoses source : sources_) {
    if (UsesBeacons(source) && model.world.beacons.anchors.empty()) {
      throw base::InputError("mapper.pose_source", 0, "",
                             std::string(MapPosesName(source)) +
                                 " needs range beacons, and the world '" + model.world.name +
                                 "' has none (a world file's beacons: section)");
    }
    if (source == MapPoses::kOdometry || source == MapPoses::kTruth) {
      throw std::invalid_argument("RunMaps: odometry and truth are not estimators");
    }
  }
  estimated_.reserve(sources_.size());
}

void RunMaps::StartEstimators(const base::Pose2& start) {
  if (!estimated_.empty()) return;
  for (const MapPoses source : sources_) {
    estimated_.push_back(
        {PoseEstimator(source, estimator_options_, model_.robot.lidar.mount, start),
         GridOn(truth_, odometry_inserter_.options()), odometry_inserter_});
  }
}

void RunMaps::OnOdometry(double stamp_s, const base::Pose2& odometry) {
  StartEstimators(odometry);
  for (Estimated& e : estimated_) e.estimator.OnOdometry(stamp_s, odometry);
}

void RunMaps::OnBeacons(const sim::BeaconRanges& ranges) {
  std::vector<BeaconRange> valid;
  for (const sim::BeaconReading& reading : ranges.readings) {
    if (!reading.valid) continue;
    const sim::Vec2& a = model_.world.beacons.anchors[reading.anchor].position;
    valid.push_back({a, reading.range_m});
  }
  for (Estimated& e : estimated_) e.estimator.OnBeacons(valid);
}

void RunMaps::OnGyro(const base::GyroSample& sample) {
  for (Estimated& e : estimated_) e.estimator.OnGyro(sample);
}

std::pair<base::Pose2, base::Pose2> RunMaps::Insert(
    const base::LaserScan& scan, const std::vector<mapper::StampedPose>& odometry,
    const std::vector<mapper::StampedPose>& truth) {
  const double start = scan.stamp_s;
  const double end =
      scan.stamp_s + scan.time_increment_s * (static_cast<double>(scan.ranges_m.size()) - 1);
  std::pair<base::Pose2, base::Pose2> true_sensor;
  for (auto [path, grid, inserter] : {std::tuple{&odometry, &by_odometry_, &odometry_inserter_},
                                      std::tuple{&truth, &by_truth_, &truth_inserter_}}) {
    if (path->empty()) continue;
    const base::Pose2 first = lidar_.SensorPose(PoseAt(*path, start));
    const base::Pose2 last = lidar_.SensorPose(PoseAt(*path, end));
    inserter->Insert(scan, first, *grid, deskew_ ? &last : nullptr);
    if (path == &truth) true_sensor = {first, last};
  }
  for (Estimated& e : estimated_) {
    const auto [first, last] = e.estimator.ScanPoses(scan, e.grid);
    e.inserter.Insert(scan, first, e.grid, deskew_ ? &last : nullptr);
  }
  if (!truth.empty()) {
    const base::Pose2 true_start = PoseAt(truth, start);
    seen_inserter_.Insert(exact_.Scan(true_start, start, unused_), exact_.SensorPose(true_start),
                          seen_);
    any_truth_ = true;
  }
  return true_sensor;
}

void RunMaps::Finish(MappingRunResult& result) {
  result.truth = truth_;
  result.map_odometry = by_odometry_.ToValues();
  result.map_truth = by_truth_.ToValues();
  result.observable.assign(truth_.data.size(), 1);
  if (any_truth_) {
    std::size_t i = 0;
    for (int iy = 0; iy < seen_.height(); ++iy) {
      for (int ix = 0; ix < seen_.width(); ++ix)
        result.observable[i++] = seen_.observed(seen_.Index(ix, iy));
    }
  }
  result.metrics_odometry = mapper::CompareMaps(result.map_odometry, truth_, &result.observable);
  result.metrics_truth = mapper::CompareMaps(result.map_truth, truth_, &result.observable);
  if (!result.truth_path.empty()) {
    result.trajectory = mapper::CompareTrajectories(result.odometry_path, result.truth_path);
  }
  StartEstimators({});  // a run without an odometry sample: empty maps
  result.estimated.clear();
  for (const Estimated& e : estimated_) {
    EstimatedMap m;
    m.source = e.estimator.source();
    m.map = e.grid.ToValues();
    m.metrics = mapper::CompareMaps(m.map, truth_, &result.observable);
    m.path = e.estimator.path();
    m.stats = e.estimator.stats();
    if (!result.truth_path.empty()) {
      m.trajectory = mapper::CompareTrajectories(m.path, result.truth_path);
      if (UsesBeacons(m.source)) {
        m.consistency = NeesAgainstTruth(m.path, e.estimator.covariances(), result.truth_path);
      }
    }
    result.estimated.push_back(std::move(m));
  }
}

}  // namespace odolab::tools

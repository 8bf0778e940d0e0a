// Mapper speed: inserting TurtleBot3 scans (360 beams up to 3.5 m) into a 5 cm grid, one thread:
// our two presets' ray walks, and OctoMap's insertPointCloud on the same scans when the build
// found liboctomap-dev (an optional dependency: `bash tools/setup.sh bench` installs it).
//   build/mapper_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "sim/lidar.h"
#include "sim/ray_caster.h"
#include "sim/rng.h"
#include "sim/robot_spec.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tools/resolve.h"

#ifdef ODOLAB_HAVE_OCTOMAP
#include <octomap/octomap.h>
#endif

namespace {

using namespace odolab;

// 256 LDS-01 scans (Gaussian noise, no-returns as +inf) from poses spread over the free space of
// turtlebot3_world, with their sensor poses.
struct Scans {
  std::vector<mapper::LaserScan> scans;
  std::vector<mapper::Pose2> sensors;
};

const Scans& TurtlebotScans() {
  static const Scans* scans = [] {
    auto* out = new Scans;
    const sim::WorldGeometry geometry =
        sim::BuildWorldGeometry(sim::LoadWorldSpec(tools::ResolveWorld("turtlebot3_world")));
    const sim::RayCaster caster(geometry);
    const sim::Lidar lidar(sim::LidarSpec{}, caster);
    sim::Rng rng(1, "mapper_bench");
    while (out->scans.size() < 256) {
      const mapper::Pose2 base{rng.Uniform(-2.3, 2.0), rng.Uniform(-2.0, 2.0),
                               rng.Uniform(-M_PI, M_PI)};
      const mapper::Pose2 sensor = lidar.SensorPose(base);
      if (caster.AnySolidNear({base.x_m, base.y_m}, 0.3)) continue;
      out->scans.push_back(lidar.Scan(base, 0.0, rng));
      out->sensors.push_back(sensor);
    }
    return out;
  }();
  return *scans;
}

void BM_InsertScan(benchmark::State& state, const char* preset) {
  const Scans& scans = TurtlebotScans();
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Preset(preset);
  mapper::OccupancyGrid grid(200, 200, 0.05, {-5.0, -5.0, 0.0}, options.min_log_odds,
                             options.max_log_odds);
  mapper::ScanInserter inserter(options);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % scans.scans.size();
    inserter.Insert(scans.scans[i], scans.sensors[i], grid);
  }
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(inserter.cell_updates()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_InsertScan, default_exact_once_per_scan, "default");
BENCHMARK_CAPTURE(BM_InsertScan, lab_bresenham, "lab");

#ifdef ODOLAB_HAVE_OCTOMAP
// OctoMap's own insertion (hash-set deduplication, occupied preferred) of the same scans as
// planar point clouds, at the same 5 cm and 3.5 m range; no-returns cleared to 3.5 m as ours.
void BM_OctomapInsertPointCloud(benchmark::State& state) {
  const Scans& scans = TurtlebotScans();
  std::vector<octomap::Pointcloud> clouds(scans.scans.size());
  for (std::size_t i = 0; i < scans.scans.size(); ++i) {
    const mapper::LaserScan& scan = scans.scans[i];
    const mapper::Pose2& s = scans.sensors[i];
    for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) {
      const float r = scan.ranges_m[b];
      if (!(r > scan.range_min_m)) continue;
      const double length = std::isfinite(r) ? r : 10.0;  // beyond maxrange: free to 3.5 m only
      const double a = s.yaw_rad + scan.angle_min_rad + b * scan.angle_increment_rad;
      clouds[i].push_back(static_cast<float>(s.x_m + length * std::cos(a)),
                          static_cast<float>(s.y_m + length * std::sin(a)), 0.0f);
    }
  }
  octomap::OcTree tree(0.05);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % clouds.size();
    tree.insertPointCloud(clouds[i],
                          octomap::point3d(scans.sensors[i].x_m, scans.sensors[i].y_m, 0.0), 3.5);
  }
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OctomapInsertPointCloud);
#endif

}  // namespace

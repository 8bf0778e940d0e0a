// odolab bench: the README's speed claims, measured in one run on the user's machine.
//
// Each figure is the median of 'repetitions' timed runs of a fixed workload (steady clock, one
// thread unless said), our code and its baseline on the same input in the same run, so their
// ratio is meaningful even on a noisy shared machine:
//   lidar_rays_per_s          RayCaster::CastFan, 360-beam scans (3.5 m) from 256 free points
//                             of turtlebot3_world
//   box2d_rays_per_s          b2World::RayCast on the same rays and world
//   lidar_beam_rays_per_s     RayCaster::Cast ray by ray on the same rays, as the simulator
//                             casts its beams (the per-cell sector lists); and
//   lidar_traversal_rays_per_s  the same rays by the cell traversal alone
//   sim_real_time_factor      simulated / wall seconds: the Waffle Pi with its LiDAR driving
//                             turtlebot3_world's lanes for 60 s
//   mapper_scans_per_s        ScanInserter, `default` preset (exact walk, once per scan), 256
//                             LDS-01 scans of turtlebot3_world into a 5 cm grid; and the `lab`
//                             walk (Bresenham, every beam) on the same scans; the default
//                             preset's two passes alone on the same walks (walk_limits.h)
//   octomap_scans_per_s       OctoMap's insertPointCloud on the same scans at 5 cm and 3.5 m
//                             (only when built with liboctomap-dev; else null)
//   scan_match_scans_per_s    ScanMatcher::Match (window +-0.1 m, +-0.2 rad, 5 cm) on the same
//                             scans against their map (match_scans.h); and the plain search
//   calibration_trials_per_s  10 m radius trials on calibration_hall on all cores
//   sparse_run_*_bytes        the grid's memory on a sparse run (sparse_run.h, 500 m on a
//                             side): resident when its pages are allocated on first touch,
//                             against the plain arrays (every page touched) in the same run, and
//                             the observed cells' own bytes; one run each (memory is not noisy)
// The workloads are also what the Google Benchmark programs in tests/bench time.
#ifndef ODOLAB_TOOLS_BENCH_BENCH_H_
#define ODOLAB_TOOLS_BENCH_BENCH_H_

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "sim/geometry.h"
#include "sim/world_geometry.h"
#include "tools/lab/control/controller.h"

namespace odolab::tools {

// 256 scan origins in the free space of 'world' (each with a return within 3.5 m along +x),
// fixed by seed.
std::vector<sim::Vec2> ScanOrigins(const sim::WorldGeometry& geometry);

// 256 LDS-01 scans (Gaussian noise, no-returns +inf) of turtlebot3_world from base poses at
// least 0.3 m from any solid, with their sensor (base_scan) poses.
struct ScanSet {
  std::vector<base::LaserScan> scans;
  std::vector<base::Pose2> sensors;
};
const ScanSet& TurtlebotScans();

// 'laps' of the lanes between turtlebot3_world's pillars: the waypoints, and a follower of them
// steered by the true pose (so that it stays on the lanes however long it runs).
std::vector<sim::Vec2> LanesPath(int laps);
std::unique_ptr<Controller> LanesLoop(int laps);

// This process's resident memory (kB), from /proc/self/statm; 0 where that is missing.
double ResidentKb();

// Whether this build can run OctoMap (found liboctomap-dev at configure time).
bool HaveOctomap();

// OctoMap's insertPointCloud of every scan of TurtlebotScans() once, into a fresh 5 cm tree;
// returns the scans inserted (0 without OctoMap).
int InsertScansWithOctomap();

struct BenchOptions {
  int repetitions = 5;
  // Scales every workload (1 = the full one, about 30 s in all on a 2-core laptop).
  double scale = 1.0;
};

struct BenchResult {
  double lidar_rays_per_s = 0.0;
  double box2d_rays_per_s = 0.0;
  double lidar_beam_rays_per_s = 0.0;
  double lidar_traversal_rays_per_s = 0.0;
  double sim_real_time_factor = 0.0;
  double mapper_scans_per_s = 0.0;
  double mapper_cells_per_s = 0.0;
  double mapper_lab_scans_per_s = 0.0;
  double mapper_visits_per_s = 0.0;        // default preset: cells walked, updated or not
  double marking_walk_visits_per_s = 0.0;  // its first pass alone: the walks marking cells
  double raster_pass_cells_per_s = 0.0;    // its second pass alone: the marked cells updated
  std::optional<double> octomap_scans_per_s;
  double scan_match_scans_per_s = 0.0;
  double scan_match_reference_scans_per_s = 0.0;
  double scan_match_recovered = 0.0;  // the share matched back to 1 cm and 5 mrad
  double calibration_trials_per_s = 0.0;
  int calibration_threads = 0;
  double sparse_run_side_m = 0.0;
  double sparse_run_resident_bytes = 0.0;  // allocated on first touch
  double sparse_run_dense_bytes = 0.0;     // every page touched: the plain arrays
  double sparse_run_observed_bytes = 0.0;  // the log-odds of the cells observed
  std::string machine;                     // CPU model and core count
  int repetitions = 0;
};

// The core-hours of 10^6 calibration trials at 'trials_per_s' on 'threads' threads.
double SweepCoreHoursPerMillion(double trials_per_s, int threads);

// Runs every measurement; 'progress' gets one line per measurement as it finishes.
BenchResult RunBench(const BenchOptions& options, std::ostream& progress);

nlohmann::json BenchToJson(const BenchResult& result);
// The README's table (Markdown), with the machine and the command.
std::string BenchToMarkdown(const BenchResult& result);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_BENCH_BENCH_H_

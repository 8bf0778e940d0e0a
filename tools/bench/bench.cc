#include "tools/bench/bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "mapper/occupancy_grid.h"
#include "mapper/odometry.h"
#include "mapper/scan_inserter.h"
#include "sim/box2d_world.h"
#include "sim/lidar.h"
#include "sim/ray_caster.h"
#include "sim/rng.h"
#include "sim/simulator.h"
#include "sim/world_spec.h"
#include "tools/bench/match_scans.h"
#include "tools/bench/sparse_run.h"
#include "tools/bench/walk_limits.h"
#include "tools/lab/calibration/experiments.h"
#include "tools/lab/control/waypoint_follower.h"
#include "tools/lab/resolve.h"
#include "tools/lab/run_loop.h"

#ifdef ODOLAB_HAVE_OCTOMAP
#include <octomap/octomap.h>
#endif

namespace odolab::tools {
namespace {

constexpr int kBeams = 360;
constexpr double kRangeMaxM = 3.5;

std::vector<sim::Vec2> BeamDirections() {
  std::vector<sim::Vec2> dirs;
  for (int i = 0; i < kBeams; ++i) {
    dirs.emplace_back(std::cos(i * M_PI / 180), std::sin(i * M_PI / 180));
  }
  return dirs;
}

// The median over 'repetitions' of work / seconds, where one call of 'run' returns its work.
double MedianRate(int repetitions, const std::function<double()>& run) {
  std::vector<double> rates;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double work = run();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    rates.push_back(work / std::max(elapsed.count(), 1e-9));
  }
  std::sort(rates.begin(), rates.end());
  const std::size_t n = rates.size();
  return n % 2 == 1 ? rates[n / 2] : 0.5 * (rates[n / 2 - 1] + rates[n / 2]);
}

std::string Machine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::max(1u, std::thread::hardware_concurrency())) +
         " cores";
}

// Rounds to three significant figures for the table.
std::string Figure(double v) {
  char text[32];
  if (v >= 1e9) {
    std::snprintf(text, sizeof text, "%.3g G", v / 1e9);
  } else if (v >= 1e6) {
    std::snprintf(text, sizeof text, "%.3g M", v / 1e6);
  } else if (v >= 1e3) {
    std::snprintf(text, sizeof text, "%.3g k", v / 1e3);
  } else {
    std::snprintf(text, sizeof text, "%.3g", v);
  }
  return text;
}

// A share as a whole percentage.
std::string Percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", 100.0 * share);
  return text;
}

}  // namespace

std::vector<sim::Vec2> ScanOrigins(const sim::WorldGeometry& geometry) {
  const sim::RayCaster caster(geometry);
  sim::Rng rng(1, "bench");
  std::vector<sim::Vec2> origins;
  while (origins.size() < 256) {
    const sim::Vec2 p(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                      rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
    if (!caster.IsInsideSolid(p) && std::isfinite(caster.Cast(p, {1, 0}, kRangeMaxM))) {
      origins.push_back(p);
    }
  }
  return origins;
}

const ScanSet& TurtlebotScans() {
  static const ScanSet* scans = [] {
    auto* out = new ScanSet;
    const sim::WorldGeometry geometry =
        sim::BuildWorldGeometry(sim::LoadWorldSpec(ResolveWorld("turtlebot3_world")));
    const sim::RayCaster caster(geometry);
    const sim::Lidar lidar(sim::LidarSpec{}, caster);
    sim::Rng rng(1, "mapper_bench");
    while (out->scans.size() < 256) {
      const base::Pose2 base{rng.Uniform(-2.3, 2.0), rng.Uniform(-2.0, 2.0),
                             rng.Uniform(-M_PI, M_PI)};
      const base::Pose2 sensor = lidar.SensorPose(base);
      if (caster.AnySolidNear({base.x_m, base.y_m}, 0.3)) continue;
      out->scans.push_back(lidar.Scan(base, 0.0, rng));
      out->sensors.push_back(sensor);
    }
    return out;
  }();
  return *scans;
}

std::vector<sim::Vec2> LanesPath(int laps) {
  std::vector<sim::Vec2> path;
  for (int lap = 0; lap < laps; ++lap) {
    for (const auto& p : {sim::Vec2(0.55, 0.55), sim::Vec2(-0.55, 0.55), sim::Vec2(-0.55, -0.55),
                          sim::Vec2(0.55, -0.55)}) {
      path.push_back(p);
    }
  }
  return path;
}

std::unique_ptr<Controller> LanesLoop(int laps) {
  WaypointFollowerOptions options;
  options.waypoints = LanesPath(laps);
  options.steer_by = PoseSource::kTruth;
  return std::make_unique<WaypointFollower>(options);
}

double ResidentKb() {
  long pages = 0;
  long resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0.0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return resident * (sysconf(_SC_PAGESIZE) / 1024.0);
}

bool HaveOctomap() {
#ifdef ODOLAB_HAVE_OCTOMAP
  return true;
#else
  return false;
#endif
}

int InsertScansWithOctomap() {
#ifdef ODOLAB_HAVE_OCTOMAP
  // The same scans as planar point clouds; no-returns (+inf) as points beyond maxrange, which
  // OctoMap clears up to maxrange only, as our default preset does.
  static const std::vector<octomap::Pointcloud>* clouds = [] {
    const ScanSet& scans = TurtlebotScans();
    auto* out = new std::vector<octomap::Pointcloud>(scans.scans.size());
    for (std::size_t i = 0; i < scans.scans.size(); ++i) {
      const base::LaserScan& scan = scans.scans[i];
      const base::Pose2& s = scans.sensors[i];
      for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) {
        const float r = scan.ranges_m[b];
        const bool hit = base::IsReturn(r, scan);
        if (!hit && !base::IsNothingWithinRange(r, scan)) continue;
        const double length = hit ? r : 10.0;
        const double a = s.yaw_rad + scan.angle_min_rad + b * scan.angle_increment_rad;
        (*out)[i].push_back(static_cast<float>(s.x_m + length * std::cos(a)),
                            static_cast<float>(s.y_m + length * std::sin(a)), 0.0f);
      }
    }
    return out;
  }();
  const ScanSet& scans = TurtlebotScans();
  octomap::OcTree tree(0.05);
  for (std::size_t i = 0; i < clouds->size(); ++i) {
    tree.insertPointCloud((*clouds)[i],
                          octomap::point3d(scans.sensors[i].x_m, scans.sensors[i].y_m, 0.0),
                          kRangeMaxM);
  }
  return static_cast<int>(clouds->size());
#else
  return 0;
#endif
}

BenchResult RunBench(const BenchOptions& options, std::ostream& progress) {
  BenchResult result;
  result.repetitions = options.repetitions;
  result.machine = Machine();
  const int reps = options.repetitions;
  const auto scaled = [&](int n) {
    return std::max(1, static_cast<int>(std::lround(n * options.scale)));
  };

  // LiDAR: ours (a fan per scan) and Box2D's, on the same rays.
  {
    const sim::WorldGeometry geometry =
        sim::BuildWorldGeometry(sim::LoadWorldSpec(ResolveWorld("turtlebot3_world")));
    const std::vector<sim::Vec2> origins = ScanOrigins(geometry);
    const std::vector<sim::Vec2> dirs = BeamDirections();
    const sim::RayCaster caster(geometry);
    const sim::Box2dWorld box2d(geometry);
    std::vector<double> ranges(kBeams);
    sim::RayCaster::FanScratch scratch;
    const int scans = scaled(20000);
    double sink = 0.0;
    result.lidar_rays_per_s = MedianRate(reps, [&] {
      for (int k = 0; k < scans; ++k) {
        caster.CastFan(origins[k % origins.size()], 0.0, M_PI / 180, dirs, kRangeMaxM, ranges,
                       scratch);
        sink += ranges[k % kBeams];
      }
      return static_cast<double>(scans) * kBeams;
    });
    const int box2d_scans = std::max(1, scans / 10);
    result.box2d_rays_per_s = MedianRate(reps, [&] {
      for (int k = 0; k < box2d_scans; ++k) {
        const sim::Vec2& o = origins[k % origins.size()];
        for (const sim::Vec2& d : dirs) {
          const double r = box2d.RayCast(o, d, kRangeMaxM);
          sink += std::isfinite(r) ? r : 0.0;
        }
      }
      return static_cast<double>(box2d_scans) * kBeams;
    });
    // Beam by beam, as the simulator casts them (each beam from the pose it fires at): the
    // per-cell sector lists against the cell traversal, on the same rays; the lists are built
    // in an untimed first pass (their cost is per cell first started from, not per ray).
    const sim::RayCaster beams(geometry, sim::RayCaster::kDefaultCellSizeM, kRangeMaxM);
    const int beam_scans = std::max(1, scans / 4);
    const auto by_beam = [&](const auto& cast) {
      for (int k = 0; k < beam_scans; ++k) {
        const sim::Vec2& o = origins[k % origins.size()];
        for (const sim::Vec2& d : dirs) {
          const double r = cast(o, d);
          sink += std::isfinite(r) ? r : 0.0;
        }
      }
      return static_cast<double>(beam_scans) * kBeams;
    };
    const auto sectors = [&](const sim::Vec2& o, const sim::Vec2& d) {
      return beams.Cast(o, d, kRangeMaxM);
    };
    by_beam(sectors);
    result.lidar_beam_rays_per_s = MedianRate(reps, [&] { return by_beam(sectors); });
    result.lidar_traversal_rays_per_s = MedianRate(reps, [&] {
      return by_beam([&](const sim::Vec2& o, const sim::Vec2& d) {
        return beams.CastByTraversal(o, d, kRangeMaxM);
      });
    });
    progress << "lidar: " << Figure(result.lidar_rays_per_s) << " rays/s, Box2D "
             << Figure(result.box2d_rays_per_s) << " rays/s; beam by beam "
             << Figure(result.lidar_beam_rays_per_s) << " rays/s, by the traversal "
             << Figure(result.lidar_traversal_rays_per_s) << " rays/s" << (sink < 0 ? " " : "")
             << "\n";
  }

  // Simulator: the Waffle Pi with its LiDAR on the lanes.
  {
    const sim::WorldSpec world = sim::LoadWorldSpec(ResolveWorld("turtlebot3_world"));
    const sim::RobotSpec robot = sim::LoadRobotSpec(ResolveRobot("waffle_pi"));
    const double simulated_s = 300.0 * options.scale;
    result.sim_real_time_factor = MedianRate(reps, [&] {
      sim::Simulator sim(world, robot, {}, 1);
      mapper::Odometry odometry(NominalOdometry(robot, mapper::OdometryOptions().integration),
                                sim.pose());
      const std::unique_ptr<Controller> loop = LanesLoop(20);
      return RunController(sim, *loop, odometry, {}, simulated_s).duration_s;
    });
    progress << "simulator: real-time factor " << Figure(result.sim_real_time_factor) << "\n";
  }

  // Mapper: both presets, then OctoMap, on the same scans.
  {
    const ScanSet& scans = TurtlebotScans();
    const int passes = scaled(40);
    const auto insert_rate = [&](const char* preset, double* cells_per_s, double* visits_per_s) {
      const mapper::ScanInserterOptions inserter_options =
          mapper::ScanInserterOptions::Preset(preset);
      mapper::OccupancyGrid grid(200, 200, 0.05, {-5.0, -5.0, 0.0}, inserter_options.min_log_odds,
                                 inserter_options.max_log_odds);
      mapper::ScanInserter inserter(inserter_options);
      std::int64_t cells_before = 0, visits_before = 0;
      double cells = 0.0, visits = 0.0, seconds = 0.0;
      const double rate = MedianRate(reps, [&] {
        const auto start = std::chrono::steady_clock::now();
        cells_before = inserter.cell_updates();
        visits_before = inserter.cell_visits();
        for (int p = 0; p < passes; ++p) {
          for (std::size_t i = 0; i < scans.scans.size(); ++i) {
            inserter.Insert(scans.scans[i], scans.sensors[i], grid);
          }
        }
        cells += static_cast<double>(inserter.cell_updates() - cells_before);
        visits += static_cast<double>(inserter.cell_visits() - visits_before);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return static_cast<double>(passes) * scans.scans.size();
      });
      if (cells_per_s != nullptr) *cells_per_s = cells / seconds;
      if (visits_per_s != nullptr) *visits_per_s = visits / seconds;
      return rate;
    };
    result.mapper_scans_per_s =
        insert_rate("default", &result.mapper_cells_per_s, &result.mapper_visits_per_s);
    result.mapper_lab_scans_per_s = insert_rate("lab", nullptr, nullptr);
    progress << "mapper: " << Figure(result.mapper_scans_per_s) << " scans/s (default), "
             << Figure(result.mapper_lab_scans_per_s) << " scans/s (lab walk)\n";
    // The default preset's two passes, each alone on the same walks (walk_limits.h).
    {
      const mapper::ScanInserterOptions defaults = mapper::ScanInserterOptions::Default();
      mapper::OccupancyGrid grid(200, 200, 0.05, {-5.0, -5.0, 0.0}, defaults.min_log_odds,
                                 defaults.max_log_odds);
      const std::vector<std::vector<FreeWalk>> walks = FreeWalks(scans, grid);
      std::vector<std::uint8_t> marks(static_cast<std::size_t>(grid.width()) * grid.height() + 1);
      result.marking_walk_visits_per_s = MedianRate(reps, [&] {
        std::int64_t visits = 0;
        for (int p = 0; p < passes; ++p) {
          for (const auto& w : walks) visits += MarkWalks(w, grid.width(), marks);
        }
        return static_cast<double>(visits);
      });
      std::vector<ScanMarks> scan_marks;
      for (const auto& w : walks) scan_marks.push_back(MarksOf(w, grid.width()));
      std::vector<std::uint8_t> scratch;
      result.raster_pass_cells_per_s = MedianRate(reps, [&] {
        std::int64_t updates = 0;
        for (int p = 0; p < passes; ++p) {
          for (const auto& m : scan_marks) {
            updates += ApplyMarks(m, defaults.miss_log_odds, scratch, grid);
          }
        }
        return static_cast<double>(updates);
      });
      progress << "mapper passes: " << Figure(result.mapper_visits_per_s)
               << " visits/s (default), its marking walks alone "
               << Figure(result.marking_walk_visits_per_s) << " visits/s, its raster pass alone "
               << Figure(result.raster_pass_cells_per_s) << " cells/s\n";
    }
    if (HaveOctomap()) {
      const int octomap_passes = std::max(1, passes / 20);
      result.octomap_scans_per_s = MedianRate(reps, [&] {
        double inserted = 0.0;
        for (int p = 0; p < octomap_passes; ++p) inserted += InsertScansWithOctomap();
        return inserted;
      });
      progress << "octomap: " << Figure(*result.octomap_scans_per_s) << " scans/s\n";
    } else {
      progress << "octomap: not built in (install liboctomap-dev and rebuild to compare)\n";
    }
  }

  // The grid's memory on a sparse run: allocated on first touch, and every page touched. Not
  // scaled: the run takes under a second, and a smaller grid would be mostly the loop.
  {
    result.sparse_run_side_m = 500.0;
    const SparseRunBytes lazy =
        RunSparseGrid(result.sparse_run_side_m, mapper::Storage::kOnFirstTouch);
    const SparseRunBytes dense = RunSparseGrid(result.sparse_run_side_m, mapper::Storage::kDense);
    result.sparse_run_resident_bytes = lazy.resident;
    result.sparse_run_dense_bytes = dense.resident;
    result.sparse_run_observed_bytes = lazy.observed;
    progress << "grid memory, sparse run " << result.sparse_run_side_m
             << " m on a side: " << Figure(lazy.resident) << "B allocated on first touch, "
             << Figure(dense.resident) << "B as plain arrays, " << Figure(lazy.observed)
             << "B observed\n";
  }

  // Scan matcher: the fast search and the plain one, on the same scans.
  {
    const int matches = scaled(256);
    MatchTurtlebotScans(true, 0, 1);  // the map, built once, outside the timing
    std::int64_t recovered = 0, tried = 0;
    result.scan_match_scans_per_s = MedianRate(reps, [&] {
      recovered += MatchTurtlebotScans(true, 0, matches);
      tried += matches;
      return static_cast<double>(matches);
    });
    result.scan_match_recovered = static_cast<double>(recovered) / static_cast<double>(tried);
    const int reference_matches = std::max(1, matches / 4);
    result.scan_match_reference_scans_per_s = MedianRate(reps, [&] {
      MatchTurtlebotScans(false, 0, reference_matches);
      return static_cast<double>(reference_matches);
    });
    progress << "scan matcher: " << Figure(result.scan_match_scans_per_s) << " scans/s, plain "
             << Figure(result.scan_match_reference_scans_per_s) << " scans/s, "
             << Percent(result.scan_match_recovered) << " matched to 1 cm and 5 mrad\n";
  }

  // Calibration: radius trials on all cores.
  {
    const sim::WorldSpec world = sim::LoadWorldSpec(ResolveWorld("calibration_hall"));
    const sim::RobotSpec robot = sim::LoadRobotSpec(ResolveRobot("waffle_pi"));
    RadiusExperimentOptions radius;
    radius.variation.start_jitter_m = 0.1;
    const int trials = scaled(200);
    result.calibration_threads =
        static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    result.calibration_trials_per_s = MedianRate(reps, [&] {
      RunRadiusExperiment(world, robot, radius, trials, 1, 0);
      return static_cast<double>(trials);
    });
    progress << "calibration: " << Figure(result.calibration_trials_per_s) << " trials/s on "
             << result.calibration_threads << " threads\n";
  }
  return result;
}

double SweepCoreHoursPerMillion(double trials_per_s, int threads) {
  return trials_per_s > 0 ? 1e6 * threads / trials_per_s / 3600.0 : 0.0;
}

nlohmann::json BenchToJson(const BenchResult& r) {
  return {
      {"lidar_rays_per_s", r.lidar_rays_per_s},
      {"box2d_rays_per_s", r.box2d_rays_per_s},
      {"lidar_beam_rays_per_s", r.lidar_beam_rays_per_s},
      {"lidar_traversal_rays_per_s", r.lidar_traversal_rays_per_s},
      {"sim_real_time_factor", r.sim_real_time_factor},
      {"mapper_scans_per_s", r.mapper_scans_per_s},
      {"mapper_cells_per_s", r.mapper_cells_per_s},
      {"mapper_lab_scans_per_s", r.mapper_lab_scans_per_s},
      {"mapper_visits_per_s", r.mapper_visits_per_s},
      {"marking_walk_visits_per_s", r.marking_walk_visits_per_s},
      {"raster_pass_cells_per_s", r.raster_pass_cells_per_s},
      {"sweep_core_hours_per_million_trials",
       SweepCoreHoursPerMillion(r.calibration_trials_per_s, r.calibration_threads)},
      {"octomap_scans_per_s",
       r.octomap_scans_per_s ? nlohmann::json(*r.octomap_scans_per_s) : nlohmann::json(nullptr)},
      {"scan_match_scans_per_s", r.scan_match_scans_per_s},
      {"scan_match_reference_scans_per_s", r.scan_match_reference_scans_per_s},
      {"scan_match_recovered", r.scan_match_recovered},
      {"calibration_trials_per_s", r.calibration_trials_per_s},
      {"calibration_threads", r.calibration_threads},
      {"sparse_run_side_m", r.sparse_run_side_m},
      {"sparse_run_resident_bytes", r.sparse_run_resident_bytes},
      {"sparse_run_dense_bytes", r.sparse_run_dense_bytes},
      {"sparse_run_observed_bytes", r.sparse_run_observed_bytes},
      {"machine", r.machine},
      {"repetitions", r.repetitions},
  };
}

std::string BenchToMarkdown(const BenchResult& r) {
  std::ostringstream md;
  const auto ratio = [](double a, double b) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1fx", b > 0 ? a / b : 0.0);
    return std::string(text);
  };
  md << "| measurement | odolab | baseline | ratio |\n|---|---|---|---|\n";
  md << "| LiDAR rays/s (360-beam scans, turtlebot3_world) | " << Figure(r.lidar_rays_per_s)
     << " | Box2D b2World::RayCast " << Figure(r.box2d_rays_per_s) << " | "
     << ratio(r.lidar_rays_per_s, r.box2d_rays_per_s) << " |\n";
  md << "| LiDAR rays/s beam by beam, as the simulator casts them (sector lists) | "
     << Figure(r.lidar_beam_rays_per_s) << " | the cell traversal "
     << Figure(r.lidar_traversal_rays_per_s) << " | "
     << ratio(r.lidar_beam_rays_per_s, r.lidar_traversal_rays_per_s) << " |\n";
  md << "| simulator real-time factor (with LiDAR) | " << Figure(r.sim_real_time_factor)
     << " | Gazebo runs the lab at about 1 | - |\n";
  const std::string octomap =
      r.octomap_scans_per_s ? Figure(*r.octomap_scans_per_s) : std::string("not built in");
  md << "| mapper scans/s, `default` preset (5 cm, " << Figure(r.mapper_cells_per_s)
     << " cells/s) | " << Figure(r.mapper_scans_per_s) << " | OctoMap insertPointCloud " << octomap
     << " | " << (r.octomap_scans_per_s ? ratio(r.mapper_scans_per_s, *r.octomap_scans_per_s) : "-")
     << " |\n";
  md << "| mapper scans/s, `lab` walk (5 cm) | " << Figure(r.mapper_lab_scans_per_s)
     << " | OctoMap insertPointCloud " << octomap << " | "
     << (r.octomap_scans_per_s ? ratio(r.mapper_lab_scans_per_s, *r.octomap_scans_per_s) : "-")
     << " |\n";
  // The share of the inserter's time its two passes alone would take for the same work.
  const double passes_share = r.mapper_visits_per_s / r.marking_walk_visits_per_s +
                              r.mapper_cells_per_s / r.raster_pass_cells_per_s;
  md << "| mapper cell visits/s, `default` preset | " << Figure(r.mapper_visits_per_s)
     << " | its two passes alone: the marking walks " << Figure(r.marking_walk_visits_per_s)
     << " visits/s, the raster pass " << Figure(r.raster_pass_cells_per_s) << " cells/s | "
     << Percent(passes_share) << " of its time |\n";
  md << "| scan matcher scans/s (5 cm, window +-0.1 m +-0.2 rad; "
     << Percent(r.scan_match_recovered) << " matched to 1 cm and 5 mrad) | "
     << Figure(r.scan_match_scans_per_s) << " | the plain correlative search "
     << Figure(r.scan_match_reference_scans_per_s) << " | "
     << ratio(r.scan_match_scans_per_s, r.scan_match_reference_scans_per_s) << " |\n";
  md << "| calibration radius trials/s (" << r.calibration_threads << " threads) | "
     << Figure(r.calibration_trials_per_s) << " | - | - |\n";
  char hours[32];
  std::snprintf(hours, sizeof hours, "%.2g",
                SweepCoreHoursPerMillion(r.calibration_trials_per_s, r.calibration_threads));
  md << "| a 10^6-trial radius sweep, core-hours | " << hours << " | - | - |\n";
  char side[32];
  std::snprintf(side, sizeof side, "%.0f", r.sparse_run_side_m);
  md << "| mapper grid memory, a sparse run " << side << " m on a side at 5 cm ("
     << Figure(r.sparse_run_observed_bytes) << "B of cells observed) | "
     << Figure(r.sparse_run_resident_bytes) << "B | plain arrays, every page touched "
     << Figure(r.sparse_run_dense_bytes) << "B | "
     << ratio(r.sparse_run_dense_bytes, r.sparse_run_resident_bytes) << " less |\n";
  md << "\nMedians of " << r.repetitions << " runs of `odolab bench` on " << r.machine
     << " (the memory row: one run of each).\n";
  return md.str();
}

}  // namespace odolab::tools

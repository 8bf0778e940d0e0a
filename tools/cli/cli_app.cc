#include "tools/cli/cli_app.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "mapper/base/input_error.h"
#include "mapper/base/input_file.h"
#include "mapper/odometry.h"
#include "tools/bench/bench.h"
#include "tools/cli/bag_command.h"
#include "tools/cli/calibrate.h"
#include "tools/cli/demo.h"
#include "tools/cli/drive.h"
#include "tools/cli/flags.h"
#include "tools/cli/map_command.h"
#include "tools/cli/render_command.h"
#include "tools/cli/replay.h"
#include "tools/cli/ros_command.h"
#include "tools/cli/scan_command.h"
#include "tools/cli/score_command.h"
#include "tools/cli/sweep.h"
#include "tools/cli/sweep_emit.h"
#include "tools/lab/calibration/experiment_registry.h"
#include "tools/lab/run_setup.h"

namespace {

using odolab::base::InputError;

using odolab::tools::Cancelled;
using odolab::tools::IsCancelled;

// A seed is a whole number from 0 to 2^64 - 1, never a negative one wrapped round: the one
// grammar of --seed, --set seed= and a scenario's seed (tools/lab/run_setup.h).
const CLI::Validator kSeedValidator(
    [](std::string& text) -> std::string {
      return odolab::tools::ParseSeed(text) ? std::string() : odolab::tools::SeedGrammarError(text);
    },
    "UINT64");

// The odometry integrations (mapper/odometry.h), as --integration takes them.
const std::vector<std::string> kIntegrationNames{"euler", "midpoint", "exact_arc"};

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;
constexpr const char* kOutOfMemory =
    "odolab: failed: out of memory (the run needed more than this machine could give; no partial "
    "file is left)\n";  // 128 + SIGINT, as a shell reports a Ctrl-C

// A command: its CLI11 subcommand and what runs when it was given (its flags already parsed).
// 'prepare' turns the flags into the command's options and checks them (throwing
// base::InputError), handing the command the token that stops it (the signal handler's); 'run'
// does the work. The flags fuzzer runs only 'prepare'. 'result', for the commands with a JSON
// result, does the work as 'run' does but returns it (their log on the stream given) and prints
// nothing: RunCommandForResult, the Python module's entry.
struct Command {
  CLI::App* app;
  std::function<void()> run;
  std::function<void(const odolab::tools::CancelToken*)> prepare =
      [](const odolab::tools::CancelToken*) {};
  std::function<nlohmann::json(std::ostream& log)> result = nullptr;
};

// --seed and --set seed=: one seed, from one place.
void RequireOneSeed(const CLI::Option* seed, const std::vector<std::string>& sets) {
  if (seed == nullptr || seed->count() == 0) return;
  for (const std::string& text : sets) {
    if (text.rfind("seed=", 0) == 0) {
      throw InputError("--set", 0, "seed", "conflicts with --seed; give the seed once");
    }
  }
}

// One --set per key: a key given twice would resolve silently to the last.
void RequireDistinctSets(const std::vector<odolab::tools::Override>& overrides) {
  for (std::size_t a = 0; a < overrides.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (overrides[a].key == overrides[b].key) {
        throw InputError("--set", 0, overrides[a].key, "is given twice; give it once");
      }
    }
  }
}

Command AddDemo(CLI::App& app) {
  struct Flags {
    odolab::tools::DemoOptions demo;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [demo] = *flags;
  CLI::App* demo_cmd = app.add_subcommand("demo", "the lab end to end on the shipped defaults");
  demo_cmd->add_option("--out", demo.out_dir, "output folder")->capture_default_str();
  demo_cmd->add_option("--seed", demo.seed, "run seed")
      ->check(kSeedValidator)
      ->capture_default_str();
  return {demo_cmd,
          [flags] {
            auto& [demo] = *flags;
            odolab::tools::RunDemo(demo, std::cerr);
          },
          [flags](const odolab::tools::CancelToken* cancel) {
            auto& [demo] = *flags;
            demo.cancel = cancel;
          }};
}

Command AddScan(CLI::App& app) {
  struct Flags {
    odolab::tools::ScanCommandOptions scan;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [scan] = *flags;
  CLI::App* scan_cmd = app.add_subcommand("scan", "one LiDAR scan from a base_link pose");
  scan_cmd->add_option("--world", scan.world, "world name or .yaml path")->required();
  scan_cmd->add_option("--pose", scan.pose, "base_link pose X,Y,YAW (m, m, rad)")->required();
  scan_cmd->add_option("--robot", scan.robot, "robot preset name or path")->capture_default_str();
  CLI::Option* scan_seed = scan_cmd->add_option("--seed", scan.seed, "noise seed")
                               ->check(kSeedValidator)
                               ->capture_default_str();
  scan_cmd->add_flag("--no-noise", scan.no_noise, "exact ranges");
  scan_cmd->add_option("--no-return", scan.no_return, "no-return value: inf (default) or zero")
      ->check(CLI::IsMember({"inf", "zero"}));
  scan_cmd->add_flag("--json", scan.json, "print the scan as one JSON object");
  scan_cmd->add_option("--set", scan.set, "override KEY=VALUE (e.g. lidar.noise=datasheet)");
  return {scan_cmd,
          [flags] {
            auto& [scan] = *flags;
            odolab::tools::RunScanCommand(scan, std::cout);
          },
          [flags, scan_seed](const odolab::tools::CancelToken*) {
            auto& [scan] = *flags;
            RequireOneSeed(scan_seed, scan.set);
            RequireDistinctSets(odolab::tools::ParseOverrides(scan.set));
          }};
}

Command AddDrive(CLI::App& app) {
  struct Flags {
    odolab::tools::DriveOptions drive;
    std::vector<std::string> drive_set;
    std::string drive_integration = "midpoint";
  };
  const auto flags = std::make_shared<Flags>();
  auto& [drive, drive_set, drive_integration] = *flags;
  CLI::App* drive_cmd =
      app.add_subcommand("drive", "run a drive script; record encoders, truth, scans");
  drive_cmd->add_option("--world", drive.world, "world name or .yaml path")->required();
  drive_cmd->add_option("--robot", drive.robot, "robot preset name or path")->capture_default_str();
  drive_cmd->add_option("--script", drive.script, "drive script (.yaml)")->required();
  drive_cmd->add_option("--out", drive.out_dir, "output folder")->required();
  CLI::Option* drive_seed = drive_cmd->add_option("--seed", drive.seed, "run seed")
                                ->check(kSeedValidator)
                                ->capture_default_str();
  drive_cmd->add_option("--set", drive_set, "override KEY=VALUE (e.g. floor.mu=0.1)");
  drive_cmd->add_option("--dt", drive.dt_s, "physics step, s")
      ->check(CLI::Range(1e-5, 0.02))
      ->capture_default_str();
  drive_cmd->add_option("--max-duration", drive.max_duration_s, "stop after this many simulated s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  drive_cmd->add_option("--integration", drive_integration, "odometry.csv's integration")
      ->check(CLI::IsMember(kIntegrationNames))
      ->capture_default_str();
  return {drive_cmd,
          [flags] {
            auto& [drive, drive_set, drive_integration] = *flags;
            odolab::tools::RunDrive(drive, std::cerr);
          },
          [flags, drive_seed](const odolab::tools::CancelToken* cancel) {
            auto& [drive, drive_set, drive_integration] = *flags;
            RequireOneSeed(drive_seed, drive_set);
            drive.overrides = odolab::tools::ParseOverrides(drive_set);
            RequireDistinctSets(drive.overrides);
            drive.integration = *odolab::mapper::ParseIntegration(drive_integration);
            drive.cancel = cancel;
          }};
}

Command AddBag(CLI::App& app) {
  struct Flags {
    odolab::tools::BagCommandOptions bag;
    std::vector<std::string> bag_set;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [bag, bag_set] = *flags;
  CLI::App* bag_cmd = app.add_subcommand(
      "bag", "run a drive script; write a ROS 1 bag with the robot's and Gazebo's topics");
  bag_cmd->add_option("--world", bag.drive.world, "world name or .yaml path")->required();
  bag_cmd->add_option("--robot", bag.drive.robot, "robot preset name or path")
      ->capture_default_str();
  bag_cmd->add_option("--script", bag.drive.script, "drive script (.yaml)")->required();
  bag_cmd->add_option("--out", bag.out, "the bag (FILE.bag)")->required();
  CLI::Option* bag_seed = bag_cmd->add_option("--seed", bag.drive.seed, "run seed")
                              ->check(kSeedValidator)
                              ->capture_default_str();
  bag_cmd->add_option("--set", bag_set, "override KEY=VALUE (e.g. floor.mu=0.1)");
  bag_cmd->add_option("--dt", bag.drive.dt_s, "physics step, s")
      ->check(CLI::Range(1e-5, 0.02))
      ->capture_default_str();
  bag_cmd
      ->add_option("--max-duration", bag.drive.max_duration_s, "stop after this many simulated s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  bag_cmd
      ->add_option("--no-return", bag.no_return,
                   "/scan's no-return value: inf (Gazebo) or zero (the real LDS-01 driver)")
      ->check(CLI::IsMember({"inf", "zero"}));
  bag_cmd
      ->add_option("--jitter", bag.jitter_s,
                   "stamp each /sensor_state (and its /odom, /tf) up to this many s late")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  bag_cmd->add_option("--drop-rate", bag.drop_rate, "drop this fraction of /sensor_state messages")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  bag_cmd
      ->add_option("--odom", bag.odom,
                   "/odom and tf odom -> base_footprint: firmware (the wheel odometry, from the "
                   "origin) or gazebo (the true pose in the world, as Gazebo's TurtleBot3)")
      ->check(CLI::IsMember({"firmware", "gazebo"}))
      ->capture_default_str();
  return {bag_cmd,
          [flags] {
            auto& [bag, bag_set] = *flags;
            odolab::tools::RunBagCommand(bag, std::cerr);
          },
          [flags, bag_seed](const odolab::tools::CancelToken* cancel) {
            auto& [bag, bag_set] = *flags;
            RequireOneSeed(bag_seed, bag_set);
            bag.drive.overrides = odolab::tools::ParseOverrides(bag_set);
            RequireDistinctSets(bag.drive.overrides);
            bag.drive.cancel = cancel;
          }};
}

Command AddRos(CLI::App& app) {
  struct Flags {
    odolab::tools::RosCommandOptions ros;
    std::vector<std::string> ros_set;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [ros, ros_set] = *flags;
  CLI::App* ros_cmd = app.add_subcommand(
      "ros",
      "be the robot on a ROS 1 graph: cmd_vel and reset in, the robot's and Gazebo's "
      "topics out, in simulated time");
  ros_cmd->add_option("--world", ros.live.world, "world name or .yaml path")->required();
  ros_cmd->add_option("--robot", ros.live.robot, "robot preset name or path")
      ->capture_default_str();
  CLI::Option* ros_seed = ros_cmd->add_option("--seed", ros.live.seed, "run seed")
                              ->check(kSeedValidator)
                              ->capture_default_str();
  ros_cmd->add_option("--set", ros_set, "override KEY=VALUE (e.g. floor.mu=0.1)");
  ros_cmd->add_option("--dt", ros.live.dt_s, "physics step, s")
      ->check(CLI::Range(1e-5, 0.02))
      ->capture_default_str();
  CLI::Option* rate = ros_cmd->add_option("--rate", ros.live.rate, "times real time")
                          ->check(CLI::Range(1e-3, 1e4))
                          ->capture_default_str();
  ros_cmd
      ->add_flag("--as-fast-as-possible", ros.as_fast_as_possible,
                 "as fast as the machine can (nodes follow /clock)")
      ->excludes(rate);
  ros_cmd
      ->add_option("--max-duration", ros.live.max_duration_s,
                   "stop after this many simulated s (default: until stopped)")
      ->check(CLI::PositiveNumber);
  ros_cmd
      ->add_option("--no-return", ros.no_return,
                   "/scan's no-return value: inf (Gazebo) or zero (the real LDS-01 driver)")
      ->check(CLI::IsMember({"inf", "zero"}));
  ros_cmd
      ->add_option("--jitter", ros.live.timing.jitter_s,
                   "stamp each /sensor_state (and its /odom, /tf) up to this many s late")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  ros_cmd
      ->add_option("--drop-rate", ros.live.timing.drop_rate,
                   "drop this fraction of /sensor_state messages")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  ros_cmd
      ->add_option("--odom", ros.odom,
                   "/odom and tf odom -> base_footprint: firmware (the wheel odometry, from the "
                   "origin) or gazebo (the true pose in the world, as Gazebo's TurtleBot3)")
      ->check(CLI::IsMember({"firmware", "gazebo"}))
      ->capture_default_str();
  return {ros_cmd, [flags] { odolab::tools::RunRosCommand(flags->ros, std::cerr); },
          [flags, ros_seed](const odolab::tools::CancelToken* cancel) {
            auto& [ros, ros_set] = *flags;
            RequireOneSeed(ros_seed, ros_set);
            ros.live.overrides = odolab::tools::ParseOverrides(ros_set);
            RequireDistinctSets(ros.live.overrides);
            ros.cancel = cancel;
          }};
}

Command AddCalibrate(CLI::App& app) {
  struct Flags {
    odolab::tools::CalibrateOptions calibrate;
    std::vector<std::string> calibrate_set;
    std::string stop_by = "odometry";
    std::string calibrate_integration;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [calibrate, calibrate_set, stop_by, calibrate_integration] = *flags;
  CLI::App* calibrate_cmd = app.add_subcommand("calibrate", "the lab's calibration experiments");
  calibrate_cmd->add_option("experiment", calibrate.experiment, "radius, separation or umbmark")
      ->required()
      ->check(CLI::IsMember(odolab::tools::ExperimentNames()));
  calibrate_cmd->add_option("--world", calibrate.world, "world name or path")
      ->capture_default_str();
  calibrate_cmd->add_option("--robot", calibrate.robot, "robot preset name or path")
      ->capture_default_str();
  calibrate_cmd->add_option("--trials", calibrate.trials, "number of trials")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  CLI::Option* calibrate_seed = calibrate_cmd->add_option("--seed", calibrate.seed, "run seed")
                                    ->check(kSeedValidator)
                                    ->capture_default_str();
  calibrate_cmd->add_option("--set", calibrate_set, "override KEY=VALUE (e.g. floor.mu=0.05)");
  calibrate_cmd->add_option("--jobs", calibrate.jobs, "threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  calibrate_cmd->add_flag("--json", calibrate.json, "print one JSON object");
  calibrate_cmd->add_option("--distance", calibrate.radius.distance_m, "radius: straight run, m")
      ->check(CLI::Range(0.1, 100.0))
      ->capture_default_str();
  calibrate_cmd->add_option("--speed", calibrate.radius.speed_mps, "radius: cruise speed, m/s")
      ->check(CLI::Range(0.01, 0.3))
      ->capture_default_str();
  calibrate_cmd->add_option("--stop-by", stop_by, "radius: stop the run by odometry, truth or time")
      ->check(CLI::IsMember({"odometry", "truth", "time"}))
      ->capture_default_str();
  calibrate_cmd
      ->add_option("--tape-noise", calibrate.radius.tape_noise_m,
                   "radius: tape measure standard deviation, m")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  calibrate_cmd
      ->add_option("--pointer-noise", calibrate.separation.pointer_noise_rad,
                   "separation: laser-pointer alignment standard deviation, rad")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str();
  calibrate_cmd->add_option("--turns", calibrate.separation.turns, "separation: in-place turns")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  calibrate_cmd
      ->add_option("--yaw-rate", calibrate.separation.yaw_rate_radps,
                   "separation: turn rate, rad/s")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  calibrate_cmd
      ->add_option("--start-jitter", calibrate.radius.variation.start_jitter_m,
                   "start position jitter per trial, m")
      ->check(CLI::Range(0.0, 1.0));
  calibrate_cmd->add_option("--side", calibrate.umbmark.side_m, "umbmark: square side, m")
      ->check(CLI::Range(0.5, 10.0))
      ->capture_default_str();
  calibrate_cmd
      ->add_option("--iterations", calibrate.umbmark.iterations,
                   "umbmark: correct-and-rerun rounds")
      ->check(CLI::Range(0, 5))
      ->capture_default_str();
  calibrate_cmd->add_flag("--breakdown", calibrate.breakdown,
                          "radius, separation: the estimate's variance by error source (runs "
                          "the trials once more per source)");
  calibrate_cmd->add_flag("--radius-from-estimate", calibrate.radius_from_estimate,
                          "separation: use r from a radius experiment run first");
  calibrate_cmd
      ->add_option("--integration", calibrate_integration,
                   "the robot's odometry (default: midpoint; umbmark: exact_arc)")
      ->check(CLI::IsMember(kIntegrationNames));
  calibrate_cmd->add_option("--from-bag", calibrate.from_bag,
                            "radius, separation: the lab's arithmetic on a ROS 1 bag's runs "
                            "(with --distance or --turns as measured)");
  calibrate_cmd
      ->add_option("--sensor-topic", calibrate.sensor_topic,
                   "with --from-bag: the turtlebot3_msgs/SensorState topic")
      ->capture_default_str();
  calibrate_cmd->add_flag("--until-rest", calibrate.until_rest,
                          "with --from-bag: end each run when the wheels are at rest, not at the "
                          "zero cmd_vel (as the lab's nodes do)");
  calibrate_cmd
      ->add_option("--cmd-topic", calibrate.cmd_topic,
                   "with --from-bag: the geometry_msgs/Twist topic the runs start and stop on")
      ->capture_default_str();
  return {calibrate_cmd,
          [flags] {
            auto& [calibrate, calibrate_set, stop_by, calibrate_integration] = *flags;
            odolab::tools::RunCalibrate(calibrate, std::cout, std::cerr);
          },
          [flags, calibrate_seed, calibrate_cmd](const odolab::tools::CancelToken* cancel) {
            auto& [calibrate, calibrate_set, stop_by, calibrate_integration] = *flags;
            RequireOneSeed(calibrate_seed, calibrate_set);
            calibrate.overrides = odolab::tools::ParseOverrides(calibrate_set);
            RequireDistinctSets(calibrate.overrides);
            calibrate.radius.stop_by = stop_by == "truth"  ? odolab::tools::StopBy::kTruth
                                       : stop_by == "time" ? odolab::tools::StopBy::kTime
                                                           : odolab::tools::StopBy::kOdometry;
            calibrate.separation.variation = calibrate.radius.variation;
            if (!calibrate_integration.empty()) {
              const auto integration = *odolab::mapper::ParseIntegration(calibrate_integration);
              calibrate.radius.integration = integration;
              calibrate.separation.integration = integration;
              calibrate.umbmark.integration = integration;
            }
            calibrate.cancel = cancel;
            if (!calibrate.from_bag.empty()) {
              // A recording is measured, not simulated: the protocol's measurement is required
              // and the simulation's flags are conflicts.
              const char* measured =
                  calibrate.experiment == "separation" ? "--turns" : "--distance";
              if (calibrate.experiment != "umbmark" &&
                  calibrate_cmd->get_option(measured)->count() == 0) {
                throw InputError(measured, 0, "",
                                 std::string("with --from-bag, give ") +
                                     (calibrate.experiment == "separation"
                                          ? "the whole turns the robot made"
                                          : "the distance the robot drove, m, by the tape"));
              }
              for (const char* name :
                   {"--world", "--trials", "--seed", "--jobs", "--speed", "--stop-by",
                    "--tape-noise", "--pointer-noise", "--yaw-rate", "--start-jitter", "--side",
                    "--iterations", "--breakdown", "--radius-from-estimate", "--integration"}) {
                if (calibrate_cmd->get_option(name)->count() > 0) {
                  throw InputError(
                      "--from-bag", 0, "",
                      std::string("excludes ") + name + ": a recording is measured, not simulated");
                }
              }
            }
          },
          [flags](std::ostream& log) {
            std::ostringstream discarded;
            return odolab::tools::RunCalibrate(flags->calibrate, discarded, log);
          }};
}

// Returns `sweep merge`, then `sweep` (a parsed merge also marks its parent as given).
std::vector<Command> AddSweep(CLI::App& app) {
  struct Flags {
    odolab::tools::SweepOptions sweep;
    std::vector<std::string> sweep_vary;
    std::vector<std::string> sweep_set;
    std::string shard = "0/1";
    std::string merge_out;
    std::vector<std::string> merge_parts;
    std::vector<std::string> emit;  // FORMAT DIR
    int emit_shards = 0;
    CLI::Option* seed_option = nullptr;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
         seed_option] = *flags;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "an experiment's bias across a parameter grid");
  sweep_cmd->add_option("--experiment", sweep.experiment, "radius, separation or umbmark")
      ->check(CLI::IsMember(odolab::tools::ExperimentNames()));
  sweep_cmd->add_option("--vary", sweep_vary, "KEY=V1,V2,... (repeatable: a grid)");
  sweep_cmd->add_option("--trials", sweep.trials, "trials per grid point")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep.out_dir, "output folder");
  sweep_cmd->add_option("--world", sweep.world, "world name or path")->capture_default_str();
  sweep_cmd->add_option("--robot", sweep.robot, "robot preset name or path")->capture_default_str();
  seed_option = sweep_cmd->add_option("--seed", sweep.seed, "run seed")
                    ->check(kSeedValidator)
                    ->capture_default_str();
  sweep_cmd->add_option("--set", sweep_set, "override KEY=VALUE for every grid point");
  sweep_cmd->add_option("--jobs", sweep.jobs, "threads (0: all cores)")->check(CLI::Range(0, 1024));
  sweep_cmd->add_option("--shard", shard, "run slice K of N (K/N, 0-based)")->capture_default_str();
  sweep_cmd
      ->add_option("--emit", emit,
                   "instead of running, write FORMAT's job scripts (slurm: a job array and the "
                   "merge after it; parallel: GNU parallel) into DIR")
      ->expected(2)
      ->type_name("FORMAT DIR");
  sweep_cmd->add_option("--shards", emit_shards, "with --emit: the shards (array tasks) to run");
  CLI::App* merge_cmd = sweep_cmd->add_subcommand("merge", "join the shards of one sweep");
  merge_cmd->add_option("--out", merge_out, "output folder")->required();
  merge_cmd->add_option("parts", merge_parts, "the shards' output folders")->required();
  // --emit: the scripts, with the sweep's own flags as given (but those the scripts set).
  const auto emit_scripts = [flags] {
    auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
           seed_option] = *flags;
    odolab::tools::SweepEmitOptions o;
    o.format = emit[0];
    o.shards = emit_shards;
    o.threads = sweep.jobs > 0 ? sweep.jobs : 1;
    o.sweep_args = {"--experiment", sweep.experiment, "--world",  sweep.world,
                    "--robot",      sweep.robot,      "--trials", std::to_string(sweep.trials)};
    if (seed_option->count() > 0) {
      o.sweep_args.insert(o.sweep_args.end(), {"--seed", std::to_string(sweep.seed)});
    }
    for (const std::string& v : sweep_vary) o.sweep_args.insert(o.sweep_args.end(), {"--vary", v});
    for (const std::string& v : sweep_set) o.sweep_args.insert(o.sweep_args.end(), {"--set", v});
    std::error_code ec;
    o.workdir = std::filesystem::current_path(ec).string();
    if (ec) throw std::runtime_error("cannot read the current folder: " + ec.message());
    o.dir = std::filesystem::absolute(emit[1]).lexically_normal().string();
    while (o.dir.size() > 1 && o.dir.back() == '/') o.dir.pop_back();
    o.out_dir = std::filesystem::absolute(sweep.out_dir).lexically_normal().string();
    o.odolab = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw std::runtime_error("cannot find odolab's own path: " + ec.message());
    return odolab::tools::EmitSweep(o);
  };
  return {
      {merge_cmd,
       [flags] {
         auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
                seed_option] = *flags;
         odolab::tools::MergeSweep(merge_parts, merge_out, std::cerr);
       },
       [](const odolab::tools::CancelToken*) {},
       [flags](std::ostream& log) {
         auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
                seed_option] = *flags;
         return odolab::tools::MergeSweep(merge_parts, merge_out, log);
       }},
      {sweep_cmd,
       [flags, emit_scripts] {
         auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
                seed_option] = *flags;
         if (!emit.empty()) {
           const odolab::tools::EmittedSweep emitted = emit_scripts();
           std::cerr << "wrote " << emit[1] << "/{";
           for (std::size_t i = 0; i < emitted.files.size(); ++i) {
             std::cerr << (i ? "," : "") << emitted.files[i];
           }
           std::cerr << "}: " << emit_shards << " shards of the sweep, merged into "
                     << sweep.out_dir << ".\nIt runs " << emitted.command << ".\nStart it with\n";
           std::cout << emitted.start << "\n";
           return;
         }
         odolab::tools::RunSweep(sweep, std::cerr);
       },
       [flags](const odolab::tools::CancelToken* cancel) {
         auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
                seed_option] = *flags;
         RequireOneSeed(seed_option, sweep_set);
         if (sweep.experiment.empty()) throw InputError("--experiment", 0, "", "is required");
         if (sweep.out_dir.empty()) throw InputError("--out", 0, "", "is required");
         for (const std::string& v : sweep_vary)
           sweep.axes.push_back(odolab::tools::ParseSweepAxis(v));
         sweep.overrides = odolab::tools::ParseOverrides(sweep_set);
         RequireDistinctSets(sweep.overrides);
         int k = -1, n = -1;
         char slash = 0;
         std::istringstream in(shard);
         in >> k >> slash >> n;
         if (!in || slash != '/' || !(in >> std::ws).eof() || n < 1 || k < 0 || k >= n) {
           throw InputError("--shard", 0, "", "expected K/N with 0 <= K < N, got '" + shard + "'");
         }
         sweep.shard = k;
         sweep.shards = n;
         if (emit.empty() != (emit_shards == 0)) {
           throw InputError(emit.empty() ? "--shards" : "--emit", 0, "",
                            emit.empty() ? "is only for --emit" : "needs --shards N");
         }
         if (!emit.empty()) {
           if (n != 1)
             throw InputError("--emit", 0, "", "excludes --shard: the scripts run every shard");
           if (emit[0] != "slurm" && emit[0] != "parallel") {
             throw InputError("--emit", 0, "",
                              "expected slurm or parallel and a folder, got '" + emit[0] + "'");
           }
           sweep.shards = emit_shards;  // the sweep is checked as the shards will run it
           try {
             odolab::tools::CheckSweep(sweep);
           } catch (const InputError& e) {
             if (e.file() != "--shard") throw;
             throw InputError("--shards", 0, e.key(), e.message());
           }
           sweep.shards = 1;
         }
         sweep.progress = ::isatty(2) != 0;
         sweep.cancel = cancel;
       },
       [flags, emit_scripts](std::ostream& log) {
         auto& [sweep, sweep_vary, sweep_set, shard, merge_out, merge_parts, emit, emit_shards,
                seed_option] = *flags;
         if (!emit.empty()) {
           const odolab::tools::EmittedSweep emitted = emit_scripts();
           return nlohmann::json{
               {"start", emitted.start}, {"command", emitted.command}, {"files", emitted.files}};
         }
         sweep.progress = false;
         return odolab::tools::RunSweep(sweep, log);
       }}};
}

Command AddMap(CLI::App& app) {
  struct Flags {
    odolab::tools::MapCommandOptions map_options;
    std::vector<std::string> map_set;
    std::uint64_t map_seed = 0;
    CLI::Option* map_seed_option = nullptr;
    bool map_quiet = false;
    std::string map_integration;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [map_options, map_set, map_seed, map_seed_option, map_quiet, map_integration] = *flags;
  CLI::App* map_cmd = app.add_subcommand(
      "map", "a scenario's mapping run (or a recording's): maps, pictures, metrics");
  map_cmd->add_option("--scenario", map_options.scenario, "scenario name or .yaml path");
  map_cmd->add_option("--from", map_options.from,
                      "instead, map a recording folder (drive's files, or your own odometry.csv)");
  map_cmd->add_option("--world", map_options.world,
                      "with --from: the world (default: the folder's summary.json)");
  map_cmd->add_option("--out", map_options.out_dir, "output folder")->required();
  map_cmd->add_option("--set", map_set, "override KEY=VALUE (after the scenario's own)");
  map_seed_option = map_cmd->add_option("--seed", map_seed, "run seed (default: the scenario's)")
                        ->check(kSeedValidator);
  map_cmd->add_option("--pose-source", map_options.pose_source,
                      "where the scans are placed: odometry, truth, ekf, scan_matching or "
                      "ekf+scan_matching, or a comma list of them (the first is map.*), or both "
                      "(odometry,truth) or all (default: the scenario's)");
  map_cmd->add_flag("--video", map_options.video, "also DIR/map.mp4: the odometry map growing");
  map_cmd->add_flag("--render-3d", map_options.render_3d,
                    "also DIR/view.png: a 3D view (OSMesa) with the robot and its last scan");
  map_cmd->add_flag("--quiet", map_quiet, "no progress or summary on stderr (errors only)");
  map_cmd
      ->add_option("--integration", map_integration,
                   "the robot's odometry (default: the scenario's, else midpoint)")
      ->check(CLI::IsMember(kIntegrationNames));
  return {map_cmd,
          [flags] {
            auto& [map_options, map_set, map_seed, map_seed_option, map_quiet, map_integration] =
                *flags;
            std::ostringstream discarded;
            odolab::tools::RunMapCommand(map_options, map_quiet ? discarded : std::cerr);
          },
          [flags](const odolab::tools::CancelToken* cancel) {
            auto& [map_options, map_set, map_seed, map_seed_option, map_quiet, map_integration] =
                *flags;
            RequireOneSeed(map_seed_option, map_set);
            map_options.overrides = odolab::tools::ParseOverrides(map_set);
            RequireDistinctSets(map_options.overrides);
            if (map_seed_option->count() > 0) map_options.seed = map_seed;
            map_options.progress = !map_quiet && ::isatty(2) != 0;
            if (!map_integration.empty()) {
              map_options.integration = *odolab::mapper::ParseIntegration(map_integration);
            }
            map_options.cancel = cancel;
          }};
}

Command AddReplay(CLI::App& app) {
  struct Flags {
    odolab::tools::ReplayOptions replay;
    std::vector<std::string> replay_set;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [replay, replay_set] = *flags;
  CLI::App* replay_cmd =
      app.add_subcommand("replay", "map a real laser log (CARMEN) or a ROS 1 bag's /scan");
  CLI::Option* log = replay_cmd->add_option(
      "--log", replay.log,
      "CARMEN log, plain or gzipped (FLASER, RLASER, ROBOTLASER1, ODOM, PARAM)");
  replay_cmd
      ->add_option("--bag", replay.bag,
                   "instead, a ROS 1 bag: /scan at the robot's odometry (--poses)")
      ->excludes(log);
  replay_cmd->add_option("--out", replay.out_dir, "output folder")->required();
  replay_cmd->add_option("--resolution", replay.resolution_m, "cell size, m")
      ->check(CLI::Range(0.005, 1.0))
      ->capture_default_str();
  replay_cmd->add_option("--preset", replay.preset, "mapper preset")
      ->check(CLI::IsMember({"default", "lab"}))
      ->capture_default_str();
  replay_cmd
      ->add_option("--usable-range", replay.usable_range_m,
                   "readings beyond this count as no-returns, m")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  replay_cmd->add_flag("--clear-no-returns", replay.clear_no_returns,
                       "let max-range readings clear free space up to the usable range");
  replay_cmd->add_option("--max-range", replay.max_range_m,
                         "FLASER/RLASER no-return range, m (default: the log's PARAM "
                         "robot_front_laser_max, else 80)");
  replay_cmd
      ->add_option("--laser", replay.laser,
                   "front laser lines to use when the log has both FLASER and ROBOTLASER1")
      ->check(CLI::IsMember({"auto", "FLASER", "ROBOTLASER1"}))
      ->capture_default_str();
  replay_cmd
      ->add_option("--poses", replay.poses,
                   "a log's: log (its corrected laser poses, the default), odometry (its raw "
                   "wheel odometry) or scan_matching (each scan matched from that odometry); a "
                   "bag's: sensor_state (wheel odometry from the encoder counters, the "
                   "default), odom or tf")
      ->check(CLI::IsMember({"log", "odometry", "scan_matching", "sensor_state", "odom", "tf"}));
  replay_cmd->add_option("--relations", replay.relations,
                         "a log's: score the poses by a SLAM-benchmark relations file "
                         "(Kummerle et al. 2009): summary.json's relative_pose_error");
  replay_cmd
      ->add_option("--robot", replay.robot,
                   "with --bag: the robot preset whose nominal wheels and LiDAR mount apply")
      ->capture_default_str();
  replay_cmd->add_option("--set", replay_set,
                         "with --bag: override a robot KEY=VALUE (robot.nominal.wheel_radius=..)");
  replay_cmd->add_option("--scan-topic", replay.scan_topic, "with --bag: sensor_msgs/LaserScan")
      ->capture_default_str();
  replay_cmd
      ->add_option("--sensor-topic", replay.sensor_topic, "with --bag: turtlebot3_msgs/SensorState")
      ->capture_default_str();
  replay_cmd->add_option("--odom-topic", replay.odom_topic, "with --bag: nav_msgs/Odometry")
      ->capture_default_str();
  return {replay_cmd,
          [flags] {
            auto& [replay, replay_set] = *flags;
            odolab::tools::RunReplay(replay, std::cerr);
          },
          [flags](const odolab::tools::CancelToken* cancel) {
            auto& [replay, replay_set] = *flags;
            replay.overrides = odolab::tools::ParseOverrides(replay_set);
            RequireDistinctSets(replay.overrides);
            replay.cancel = cancel;
          }};
}

Command AddScore(CLI::App& app) {
  const auto options = std::make_shared<odolab::tools::ScoreOptions>();
  CLI::App* score_cmd =
      app.add_subcommand("score", "score any map_server map against a world's ground truth");
  score_cmd
      ->add_option("--map", options->map,
                   "map_server YAML (with its PGM or PNG), or a ROS 1 bag with the map on "
                   "--map-topic")
      ->required();
  score_cmd
      ->add_option("--map-topic", options->map_topic,
                   "with a bag: the nav_msgs/OccupancyGrid topic (its last message)")
      ->capture_default_str();
  score_cmd
      ->add_option("--frame", options->frame,
                   "world: the map is in the world's frame; odom: in the odom frame of a run "
                   "from the world's spawn (a ROS node's map on the firmware's /odom)")
      ->check(CLI::IsMember({"world", "odom"}))
      ->capture_default_str();
  score_cmd->add_option("--world", options->world, "world name or .yaml path")->required();
  score_cmd->add_flag("--align", options->align,
                      "first find the rigid transform that fits the map to the truth");
  score_cmd->add_flag("--json", options->json, "the scores as JSON on stdout");
  return {score_cmd, [options] { odolab::tools::RunScore(*options, std::cout, std::cerr); },
          [](const odolab::tools::CancelToken*) {},
          [options](std::ostream& log) {
            std::ostringstream discarded;
            return odolab::tools::RunScore(*options, discarded, log);
          }};
}

Command AddRender(CLI::App& app) {
  struct Flags {
    odolab::tools::RenderCommandOptions render;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [render] = *flags;
  CLI::App* render_cmd =
      app.add_subcommand("render", "a top-down (or --3d perspective) picture of a world");
  render_cmd->add_option("--world", render.world, "world name or .yaml path")->required();
  render_cmd->add_option("--out", render.out, "output image (.png)")->required();
  render_cmd->add_option("--robot", render.robot, "robot preset name or path")
      ->capture_default_str();
  CLI::Option* pose = render_cmd->add_option("--pose", render.pose,
                                             "robot base_link pose X,Y,YAW (default: spawn)");
  CLI::Option* scan =
      render_cmd->add_flag("--scan", render.scan, "draw one LiDAR scan from the robot");
  CLI::Option* three_d = render_cmd->add_flag(
      "--3d", render.three_d, "a perspective view of the extruded world (OSMesa, off-screen)");
  CLI::Option* seed = render_cmd->add_option("--seed", render.seed, "noise seed for --scan")
                          ->check(kSeedValidator)
                          ->capture_default_str();
  CLI::Option* scale = render_cmd->add_option("--pixels-per-m", render.pixels_per_m, "scale")
                           ->check(CLI::PositiveNumber)
                           ->capture_default_str();
  render_cmd
      ->add_option("--truth", render.truth_resolution,
                   "write the ground-truth raster at this cell size (m) instead")
      ->check(CLI::PositiveNumber)
      // The raster has no robot, scan or picture scale, and is not the 3D view: a flag it would
      // ignore is a conflict to report, not to resolve silently.
      ->excludes(three_d)
      ->excludes(pose)
      ->excludes(scan)
      ->excludes(seed)
      ->excludes(scale);
  three_d->excludes(scale);
  return {render_cmd,
          [flags] {
            auto& [render] = *flags;
            odolab::tools::RunRenderCommand(render, std::cerr);
          },
          [flags](const odolab::tools::CancelToken* cancel) {
            auto& [render] = *flags;
            render.cancel = cancel;
          }};
}

Command AddBench(CLI::App& app) {
  struct Flags {
    odolab::tools::BenchOptions bench;
    bool bench_json = false;
    bool bench_markdown = false;
  };
  const auto flags = std::make_shared<Flags>();
  auto& [bench, bench_json, bench_markdown] = *flags;
  CLI::App* bench_cmd =
      app.add_subcommand("bench", "measure the speed claims on this machine (about 30 s)");
  bench_cmd->add_flag("--json", bench_json, "print the figures as JSON on stdout");
  bench_cmd->add_flag("--markdown", bench_markdown, "print the README's table on stdout");
  bench_cmd->add_option("--repetitions", bench.repetitions, "timed runs per figure (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  bench_cmd->add_option("--scale", bench.scale, "scale every timed workload (1: full)")
      ->check(CLI::Range(0.001, 100.0))
      ->capture_default_str();
  return {bench_cmd, [flags] {
            auto& [bench, bench_json, bench_markdown] = *flags;
            const odolab::tools::BenchResult result = odolab::tools::RunBench(bench, std::cerr);
            if (bench_json) std::cout << odolab::tools::BenchToJson(result).dump(2) << "\n";
            if (bench_markdown || !bench_json) std::cout << odolab::tools::BenchToMarkdown(result);
          }};
}

// Every command on one CLI11 app.
struct CommandTable {
  CLI::App app{"odolab: a TurtleBot3 simulator with a LiDAR mapper and a calibration harness"};
  std::vector<Command> commands;
};

std::unique_ptr<CommandTable> MakeCommands() {
  auto table = std::make_unique<CommandTable>();
  CLI::App& app = table->app;
  app.require_subcommand(1);
  std::vector<Command>& commands = table->commands;
  commands = {AddDemo(app), AddScan(app), AddDrive(app),
              AddBag(app),  AddRos(app),  AddCalibrate(app)};
  for (Command& c : AddSweep(app)) commands.push_back(std::move(c));
  for (Command c : {AddMap(app), AddReplay(app), AddScore(app), AddRender(app), AddBench(app)}) {
    commands.push_back(std::move(c));
  }
  return table;
}

}  // namespace

namespace odolab::tools {

nlohmann::json RunCommandForResult(const std::vector<std::string>& args, std::ostream& log,
                                   const CancelToken* cancel) {
  const std::string name = args.empty() ? std::string("odolab") : args[0];
  for (const std::string& arg : args) {
    if (base::FindNonUtf8(arg)) {
      throw InputError(name, 0, "", "argument '" + base::EscapeBytes(arg) + "' is not UTF-8");
    }
  }
  const std::unique_ptr<CommandTable> table = MakeCommands();
  std::vector<const char*> argv = {"odolab"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  try {
    table->app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    throw InputError(name, 0, "", e.what());
  }
  // The deepest command given (`sweep merge` before `sweep`, as the table lists them).
  for (const Command& command : table->commands) {
    if (!*command.app) continue;
    if (!command.result) throw InputError(name, 0, "", "has no result to return");
    command.prepare(cancel);
    if (IsCancelled(cancel)) throw Cancelled("before the command started");
    nlohmann::json result = command.result(log);
    if (IsCancelled(cancel)) throw Cancelled("as the command finished");
    return result;
  }
  throw InputError(name, 0, "", "is not a command");
}

int OdolabMain(int argc, const char* const* argv, bool run, std::ostream& err,
               CancelToken* cancel) {
  // One message per bad input: ours (naming the file, line and key), not OpenCV's own as well.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  // Every argument goes on into messages and JSON outputs: it must be UTF-8, as they are.
  for (int i = 1; i < argc; ++i) {
    if (const auto bad = base::FindNonUtf8(argv[i])) {
      err << "odolab: error: argument " << i << " '" << base::EscapeBytes(argv[i])
          << "' is not UTF-8 (byte "
          << base::EscapeBytes(std::string(1, static_cast<char>(bad->byte)))
          << "): odolab's outputs are UTF-8 JSON\n";
      return kExitBadInput;
    }
  }
  const std::unique_ptr<CommandTable> table = MakeCommands();
  CLI::App& app = table->app;
  const std::vector<Command>& commands = table->commands;

  // An unknown command gets a message naming it (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* command : app.get_subcommands({})) {
      known = known || command->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + command->get_name();
    }
    if (!known) {
      err << "odolab: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return run ? app.exit(e) : 0;
  } catch (const CLI::CallForAllHelp& e) {
    return run ? app.exit(e) : 0;
  } catch (const CLI::CallForVersion& e) {
    return run ? app.exit(e) : 0;
  } catch (const CLI::ParseError& e) {
    err << "odolab: error: " << e.what() << "\n";
    err << "Run with --help for usage.\n";
    return kExitBadInput;
  }

  try {
    for (const Command& command : commands) {
      if (*command.app) {
        command.prepare(cancel);
        if (!run) return 0;
        // A signal before the work began (even before main: the handler is installed first).
        if (IsCancelled(cancel)) throw Cancelled("before the command started");
        command.run();
        if (IsCancelled(cancel)) throw Cancelled("as the command finished");
        return 0;
      }
    }
  } catch (const InputError& e) {
    err << "odolab: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Cancelled& e) {
    err << "odolab: interrupted " << e.what() << "; no partial file is left\n";
    return kExitInterrupted;
  } catch (const std::bad_alloc&) {
    err << kOutOfMemory;
    return kExitFailure;
  } catch (const cv::Exception& e) {
    // OpenCV's allocator reports its own failure (a picture of a large map).
    if (e.code == cv::Error::StsNoMem) {
      err << kOutOfMemory;
    } else {
      err << "odolab: failed: " << e.what() << "\n";
    }
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "odolab: failed: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitFailure;
}

}  // namespace odolab::tools

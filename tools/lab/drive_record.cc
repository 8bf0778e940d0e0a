#include "tools/lab/drive_record.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "mapper/base/input_error.h"
#include "sim/simulator.h"
#include "tools/lab/drive_script.h"
#include "tools/lab/resolve.h"

namespace odolab::tools {

void RequirePhysicsStep(const sim::RobotSpec& robot, const sim::SimOptions& options,
                        const std::string& flag) {
  const double fastest_hz =
      std::max({robot.encoder.rate_hz, robot.lidar.rate_hz,
                options.imu_enabled ? robot.imu.rate_hz : 0.0, options.control_rate_hz});
  if (options.dt_s > 1.0 / fastest_hz) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "%g s is longer than one period of the fastest clock (%g Hz: the encoder, "
                  "LiDAR, IMU or control loop)",
                  options.dt_s, fastest_hz);
    throw base::InputError(flag, 0, "", text);
  }
}

DriveRecord RecordDrive(const DriveOptions& options, const std::function<void()>& ready) {
  DriveRecord record;
  record.setup = LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  record.overrides = options.overrides;
  record.dt_s = options.dt_s;
  const RunSetup& setup = record.setup;
  std::unique_ptr<Controller> controller;
  if (!options.script_text.empty()) {
    controller =
        DriveScriptFromYaml(base::YamlValue::LoadString(options.script_text, options.script_label));
  } else if (options.script.empty()) {
    throw base::InputError("--script", 0, "", "a script is required");
  } else {
    controller = LoadDriveScript(ResolveScript(options.script));
  }
  sim::SimOptions sim_options;
  sim_options.dt_s = options.dt_s;
  RequirePhysicsStep(setup.robot, sim_options, "--dt");
  sim::Simulator sim(setup.world, setup.robot, sim_options, setup.seed);
  mapper::Odometry odometry(NominalOdometry(setup.robot, options.integration), sim.pose());
  if (ready) ready();

  RunSinks sinks;
  sinks.On<base::EncoderSample>(
      [&](const base::EncoderSample& sample) { record.encoders.push_back(sample); });
  sinks.On<OdometrySample>(
      [&](const OdometrySample& sample) { record.odometry.push_back(sample); });
  sinks.On<sim::TruthSample>(
      [&](const sim::TruthSample& sample) { record.truth.push_back(sample); });
  const sim::Lidar& lidar_model = sim.lidar();
  sinks.On<CommandSample>([&](const CommandSample& sample) { record.commands.push_back(sample); });
  sinks.On<sim::BeaconRanges>(
      [&](const sim::BeaconRanges& ranges) { record.beacons.push_back(ranges); });
  sinks.On<sim::GyroReading>([&](const sim::GyroReading& g) { record.gyro.push_back(g); });
  sinks.On<sim::LidarRevolution>([&](const sim::LidarRevolution& revolution) {
    record.scans.push_back({*revolution.scan, revolution.true_start_pose,
                            lidar_model.SensorPose(revolution.true_start_pose)});
  });
  record.result =
      RunController(sim, *controller, odometry, sinks, options.max_duration_s, options.cancel);
  record.contact_steps = sim.contact_steps();
  return record;
}

}  // namespace odolab::tools

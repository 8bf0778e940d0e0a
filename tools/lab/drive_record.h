// A drive script's run, recorded: what the robot's sensors said, what it was commanded and where
// it really was, in time order. `odolab drive` writes it as files, `odolab bag` as a ROS 1 bag,
// and the Python module's odolab.drive returns it.
#ifndef ODOLAB_TOOLS_LAB_DRIVE_RECORD_H_
#define ODOLAB_TOOLS_LAB_DRIVE_RECORD_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/odometry.h"
#include "sim/beacon_sensor.h"
#include "sim/gyro_sensor.h"
#include "sim/robot_spec.h"
#include "sim/sim_options.h"
#include "sim/truth_sensor.h"
#include "tools/lab/cancel.h"
#include "tools/lab/run_loop.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

struct DriveOptions {
  std::string world = "turtlebot3_world";
  std::string robot = "waffle_pi";
  std::string script;       // a drive script's name or path, or else:
  std::string script_text;  // its YAML text (the Python module's list of steps), named in
  std::string script_label = "script";  // messages as this
  std::string out_dir;
  std::uint64_t seed = 1;
  std::vector<Override> overrides;
  double dt_s = 0.005;
  mapper::Integration integration = mapper::Integration::kMidpoint;  // odometry.csv's
  double max_duration_s = 3600.0;
  const CancelToken* cancel = nullptr;
};

// One LiDAR revolution of a drive, with the truth the robot never has.
struct RecordedScan {
  base::LaserScan scan;
  base::Pose2 true_base_pose;   // base_link when beam 0 fired
  base::Pose2 true_lidar_pose;  // base_scan then
};

// Everything a drive recorded, in time order: what `odolab drive` writes and the Python
// module's odolab.drive returns.
struct DriveRecord {
  RunSetup setup;
  std::vector<Override> overrides;
  double dt_s = 0.0;
  std::vector<base::EncoderSample> encoders;
  std::vector<sim::TruthSample> truth;
  std::vector<OdometrySample> odometry;
  std::vector<RecordedScan> scans;
  std::vector<CommandSample> commands;     // every command, as the control loop latched it
  std::vector<sim::BeaconRanges> beacons;  // the world's range beacons (none without anchors)
  std::vector<sim::GyroReading> gyro;      // the IMU's gyro samples
  RunResult result;
  std::int64_t contact_steps = 0;
};

// Runs options.script (options.out_dir unused); calls 'ready', if given, once the inputs are
// loaded and checked, before the simulation starts (the CLI checks its output folder there).
// Throws base::InputError on bad input and Cancelled when options.cancel is cancelled.
DriveRecord RecordDrive(const DriveOptions& options, const std::function<void()>& ready = {});

// Throws base::InputError naming 'flag' if a physics step of 'dt_s' would span two ticks of the
// robot's fastest clock (the encoder, the LiDAR or the control loop), which the step samples.
void RequirePhysicsStep(const sim::RobotSpec& robot, const sim::SimOptions& options,
                        const std::string& flag);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_DRIVE_RECORD_H_

// RunController: the robot's software loop around a Simulator. Every encoder sample updates the
// odometry and asks the controller for the next command (30 Hz, as the TurtleBot3's control
// loop); every message of every sensor, and each odometry estimate, goes to the subscribers of
// its type as it arrives (an encoder sample is followed by the estimate it gave).
#ifndef ODOLAB_TOOLS_LAB_RUN_LOOP_H_
#define ODOLAB_TOOLS_LAB_RUN_LOOP_H_

#include <cstdint>
#include <functional>

#include "mapper/odometry.h"
#include "sim/lidar_sensor.h"
#include "sim/simulator.h"
#include "sim/step_events.h"
#include "sim/truth_sensor.h"
#include "tools/lab/cancel.h"
#include "tools/lab/control/controller.h"

namespace odolab::tools {

// The robot software's pose estimate after an encoder sample (a message of the run loop's).
struct OdometrySample {
  double stamp_s = 0.0;
  base::Pose2 pose;
};

// Subscribe with On<base::EncoderSample>, On<sim::TruthSample>, On<sim::LidarRevolution>,
// On<OdometrySample>, or any other sensor's message type.
using RunSinks = sim::Subscribers;

struct RunResult {
  bool completed = false;  // the controller finished (else the time limit ended the run)
  double duration_s = 0.0;
  base::Pose2 start_truth;
  base::Pose2 end_truth;
  base::Pose2 end_odometry;
  std::int64_t left_ticks = 0;  // counted during the run, unwrapped
  std::int64_t right_ticks = 0;
};

// Returns the odometry options the robot's software uses: the preset's nominal radius and
// separation and its encoder resolution, with the given integration.
mapper::OdometryOptions NominalOdometry(const sim::RobotSpec& robot,
                                        mapper::Integration integration);

// Runs 'controller' until it is done or 'max_duration_s' of simulated time has passed. Throws
// Cancelled ("at simulated t = ... s") at the first encoder sample after 'cancel' is cancelled.
RunResult RunController(sim::Simulator& sim, Controller& controller, mapper::Odometry& odometry,
                        const RunSinks& sinks, double max_duration_s,
                        const CancelToken* cancel = nullptr);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_RUN_LOOP_H_

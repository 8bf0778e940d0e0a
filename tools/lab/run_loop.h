// RunController: the robot's software loop around a Simulator. Every encoder sample updates the
// odometry and asks the controller for the next command (30 Hz, as the TurtleBot3's control
// loop); samples, truth and scans go to the sinks as they arrive.
#ifndef ODOLAB_TOOLS_LAB_RUN_LOOP_H_
#define ODOLAB_TOOLS_LAB_RUN_LOOP_H_

#include <cstdint>
#include <functional>

#include "mapper/odometry.h"
#include "sim/simulator.h"
#include "tools/lab/cancel.h"
#include "tools/lab/control/controller.h"

namespace odolab::tools {

struct RunSinks {
  std::function<void(const base::EncoderSample&)> encoder;
  std::function<void(const sim::TruthSample&)> truth;
  std::function<void(double stamp_s, const base::Pose2& odometry)> odometry;
  // A completed revolution and the true base_link pose when its first beam fired.
  std::function<void(const base::LaserScan&, const base::Pose2& start_truth)> scan;
};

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

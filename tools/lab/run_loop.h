// RunController: the robot's software loop around a Simulator. Every encoder sample updates the
// odometry and asks the controller for the next command (30 Hz, as the TurtleBot3's control
// loop); every message of every sensor, and each odometry estimate, goes to the subscribers of
// its type as it arrives (an encoder sample is followed by the estimate it gave).
#ifndef ODOLAB_TOOLS_LAB_RUN_LOOP_H_
#define ODOLAB_TOOLS_LAB_RUN_LOOP_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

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

// A command the control loop latched (a message of the run loop's, as a cmd_vel): the first at
// the start, then one after each encoder sample.
struct CommandSample {
  double stamp_s = 0.0;
  base::Twist twist;
};

// Subscribe with On<base::EncoderSample>, On<sim::TruthSample>, On<sim::LidarRevolution>,
// On<OdometrySample>, On<CommandSample>, or any other sensor's message type.
using RunSinks = sim::Subscribers;

// Commanded to move, the robot made no progress: less than kStuckProgressM and kStuckTurnRad in
// kStuckWindowS of commanded motion (at least kStuckMinSpeedMps or kStuckMinTurnRadps).
inline constexpr double kStuckWindowS = 5.0;
inline constexpr double kStuckProgressM = 0.01;
inline constexpr double kStuckTurnRad = 0.02;
inline constexpr double kStuckMinSpeedMps = 0.005;
inline constexpr double kStuckMinTurnRadps = 0.02;

struct StuckEvent {
  double since_s = 0.0;  // when the window without progress began
  double t_s = 0.0;      // when it was declared (the run ended there)
  base::Pose2 pose;      // the true base_link pose then
};

// What the truth saw go wrong in a run, which the robot's own software cannot see: a chassis
// in contact with a solid, a robot stuck, a run cut by its time limit.
struct RunIncidents {
  std::int64_t contact_steps = 0;                  // steps the chassis touched a solid
  double contact_s = 0.0;                          // their simulated time
  std::optional<sim::ContactEvent> first_contact;  // the run's first
  std::optional<StuckEvent> stuck;
  bool time_limit = false;  // the time limit ended the run before the controller finished
  double time_limit_s = 0.0;

  bool clean() const { return contact_steps == 0 && !stuck && !time_limit; }
  // Adds 'other' (a later run of the same experiment): counts add, the first events stay.
  void Merge(const RunIncidents& other);
};

// One line a person reads, e.g. "touched a solid at (1.234, 0.500) m at t = 12.30 s (the robot at
// (1.000, 0.400, 0.100)), 51 steps (1.70 s) in contact; stuck since t = 14.00 s at ...";
// empty when the run was clean.
std::string DescribeIncidents(const RunIncidents& incidents);

// The incidents as a word for a table cell: "contact", "stuck", "time_limit", joined by '+'
// ("contact+stuck"); empty when the run was clean.
std::string IncidentCode(const RunIncidents& incidents);

struct RunResult {
  bool completed = false;  // the controller finished (else the time limit or being stuck ended it)
  RunIncidents incidents;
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

// Runs 'controller' until it is done, stuck, or 'max_duration_s' of simulated time has passed,
// recording the run's incidents. Throws
// Cancelled ("at simulated t = ... s") at the first encoder sample after 'cancel' is cancelled.
RunResult RunController(sim::Simulator& sim, Controller& controller, mapper::Odometry& odometry,
                        const RunSinks& sinks, double max_duration_s,
                        const CancelToken* cancel = nullptr);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_RUN_LOOP_H_

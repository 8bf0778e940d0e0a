// The lab's calibration arithmetic on a recording (a real robot's bag, or odolab's), as the
// ROB521 Lab III nodes do it: a run starts at the first cmd_vel that commands the motion (a
// non-zero linear speed for the radius, a non-zero yaw rate for the separation) and ends at the
// first one after it that commands exactly zero; while a run lasts, every /sensor_state message
// adds its int32 difference from the message before it (whenever that one came), so counters
// that start anywhere and wrap are handled, and a dropped message only merges two differences.
//
//   radius      r = 2 x / (dphi_r + dphi_l)        x the distance driven (the tape)
//   separation  b = r (dphi_r - dphi_l) / (2 pi N)  N the whole turns made (the laser pointer)
#ifndef ODOLAB_TOOLS_LAB_CALIBRATION_RECORDED_RUNS_H_
#define ODOLAB_TOOLS_LAB_CALIBRATION_RECORDED_RUNS_H_

#include <cstdint>
#include <vector>

#include "mapper/base/messages.h"
#include "tools/lab/run_loop.h"

namespace odolab::tools {

// The recording's /sensor_state and /cmd_vel messages as the node received them, in order: each
// stamp_s is the message's arrival (the bag's time), not its header stamp.

enum class RunMotion { kStraight, kTurn };

struct RecordedRun {
  double start_s = 0.0;  // the commanding cmd_vel
  double end_s = 0.0;    // the zero one (kWheelsAtRest: the message at rest after it)
  std::int64_t left_ticks = 0;
  std::int64_t right_ticks = 0;
  int messages = 0;            // /sensor_state messages in the run
  double longest_gap_s = 0.0;  // between two of them (a real robot's drops)
};

// Where a run ends: at the zero cmd_vel (the lab's nodes), or at the first /sensor_state after it
// that shows both wheels at rest (no tick since the message before): a robot still rolling when
// the command returns to zero, or whose messages arrive late, is counted to its stop.
enum class RunEnd { kZeroCommand, kWheelsAtRest };

// The runs of 'motion' in the recording, in order. A run still commanded at the end of the
// recording is left out (the node never computed it).
std::vector<RecordedRun> FindRuns(const std::vector<base::EncoderSample>& ticks,
                                  const std::vector<CommandSample>& commands, RunMotion motion,
                                  RunEnd end = RunEnd::kZeroCommand);

// r = 2 x / (dphi_r + dphi_l), dphi = ticks * 2 pi / ticks_per_rev.
double RadiusFromRun(const RecordedRun& run, double distance_m, int ticks_per_rev);
// b = r (dphi_r - dphi_l) / (2 pi turns).
double SeparationFromRun(const RecordedRun& run, double turns, double radius_m, int ticks_per_rev);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CALIBRATION_RECORDED_RUNS_H_

#include "tools/lab/calibration/recorded_runs.h"

#include <algorithm>
#include <cmath>

namespace odolab::tools {
namespace {

// The int32 counter's step from 'from' to 'to', as a consumer of the wrapping counter takes it.
std::int64_t Step(std::int32_t from, std::int32_t to) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(to) -
                                   static_cast<std::uint32_t>(from));
}

bool Commands(const CommandSample& c, RunMotion motion) {
  return motion == RunMotion::kStraight ? c.twist.linear_mps != 0.0 : c.twist.angular_radps != 0.0;
}

}  // namespace

std::vector<RecordedRun> FindRuns(const std::vector<base::EncoderSample>& ticks,
                                  const std::vector<CommandSample>& commands, RunMotion motion,
                                  RunEnd end) {
  // The runs' time spans first, from the commands alone.
  std::vector<RecordedRun> runs;
  bool running = false;
  for (const CommandSample& c : commands) {
    if (!running && Commands(c, motion)) {
      running = true;
      runs.push_back({});
      runs.back().start_s = c.stamp_s;
    } else if (running && !Commands(c, motion)) {  // exactly zero
      running = false;
      runs.back().end_s = c.stamp_s;
    }
  }
  if (running) runs.pop_back();
  if (end == RunEnd::kWheelsAtRest) {
    // Each run goes on to the first message after its zero command that shows no motion (and
    // never into the next run).
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const double limit = r + 1 < runs.size() ? runs[r + 1].start_s : INFINITY;
      double at_rest = runs[r].end_s;
      for (std::size_t i = 1; i < ticks.size(); ++i) {
        if (ticks[i].stamp_s <= runs[r].end_s) continue;
        if (ticks[i].stamp_s >= limit) break;
        at_rest = ticks[i].stamp_s;
        if (ticks[i].left_ticks == ticks[i - 1].left_ticks &&
            ticks[i].right_ticks == ticks[i - 1].right_ticks)
          break;
      }
      runs[r].end_s = at_rest;
    }
  }
  // Then each message's step, into the run that was recording when it arrived.
  std::size_t r = 0;
  double last_t = 0.0;
  for (std::size_t i = 1; i < ticks.size() && r < runs.size(); ++i) {
    const double t = ticks[i].stamp_s;
    while (r < runs.size() && t > runs[r].end_s) {
      ++r;
      last_t = 0.0;
    }
    if (r == runs.size() || t < runs[r].start_s) continue;
    RecordedRun& run = runs[r];
    run.left_ticks += Step(ticks[i - 1].left_ticks, ticks[i].left_ticks);
    run.right_ticks += Step(ticks[i - 1].right_ticks, ticks[i].right_ticks);
    if (run.messages > 0) run.longest_gap_s = std::max(run.longest_gap_s, t - last_t);
    ++run.messages;
    last_t = t;
  }
  return runs;
}

double RadiusFromRun(const RecordedRun& run, double distance_m, int ticks_per_rev) {
  const double per_tick = 2.0 * M_PI / ticks_per_rev;
  return 2.0 * distance_m / (static_cast<double>(run.right_ticks + run.left_ticks) * per_tick);
}

double SeparationFromRun(const RecordedRun& run, double turns, double radius_m, int ticks_per_rev) {
  const double per_tick = 2.0 * M_PI / ticks_per_rev;
  return radius_m * static_cast<double>(run.right_ticks - run.left_ticks) * per_tick /
         (2.0 * M_PI * turns);
}

}  // namespace odolab::tools

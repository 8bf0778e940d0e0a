// A sweep: an experiment's trials across a grid of parameters (the cartesian product of axes of
// --set values), with the analytic prediction where one exists. The unit of work is one trial of
// one grid point; work item w = point * trials + trial. Every item draws from its own seed, so
// any split of the items (shards on a cluster) gives the same rows as one run. The files (CSV,
// Markdown, JSON) are the CLI's (tools/cli/sweep.h); the plot is tools/render/sweep_plot.h.
#ifndef ODOLAB_TOOLS_LAB_SWEEP_H_
#define ODOLAB_TOOLS_LAB_SWEEP_H_

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/model.h"
#include "tools/lab/calibration/experiment_registry.h"
#include "tools/lab/calibration/statistics.h"
#include "tools/lab/cancel.h"

namespace odolab::tools {

struct SweepAxis {
  std::string key;                  // an override key, e.g. robot.wheel_radius_left
  std::vector<std::string> values;  // as written
};

// Parses "KEY=V1,V2,..." given to --vary. Throws base::InputError naming --vary.
SweepAxis ParseSweepAxis(const std::string& text);

// The sweep's size limits, as bad input before any grid point is loaded: at most
// kMaxSweepPoints grid points and kMaxSweepTrials trials in all (10 M trials: a day on two
// cores, 15 minutes on 100 shards; its rows take about 1 GB to merge).
inline constexpr std::int64_t kMaxSweepPoints = 10'000;
inline constexpr std::int64_t kMaxSweepTrials = 10'000'000;

// The number of grid points of 'axes' (the product of their sizes, saturated: never overflows).
std::int64_t GridPointCount(const std::vector<SweepAxis>& axes);

// Throws base::InputError (naming --vary, --trials or --shard) unless 'axes' x 'trials' is within
// the limits and 'shards' is at most the number of trials (a shard of no trials is a mistake).
void CheckSweepSize(const std::vector<SweepAxis>& axes, std::int64_t trials, std::int64_t shards);

// Returns the grid points: the cartesian product of the axes' values, the first axis varying
// slowest.
std::vector<std::vector<std::string>> GridPoints(const std::vector<SweepAxis>& axes);

// One trial of one grid point, as a row of trials.csv.
struct SweepRow {
  int point = 0;
  int trial = 0;
  double estimate = 0.0;
  double truth = 0.0;
  double prediction = NAN;
  double quantization_bound = NAN;
  double secondary = NAN;
  std::string incident;  // IncidentCode of a failed trial; empty if valid
};

// Runs work items 'items' (w = point * trials_per_point + trial) of 'experiment' on 'jobs'
// threads, point p on models[p] seeded TrialSeed(seeds[p], p); returns the rows in item order.
// Calls on_done(finished, total) after each item (from any thread, one at a time). Throws
// Cancelled once 'cancel' is cancelled.
std::vector<SweepRow> RunSweepItems(const Experiment& experiment,
                                    const std::vector<std::shared_ptr<const sim::Model>>& models,
                                    const std::vector<std::uint64_t>& seeds,
                                    const std::vector<int>& items, int trials_per_point, int jobs,
                                    const std::function<void(int, int)>& on_done,
                                    const CancelToken* cancel);

struct PointSummary {
  Summary estimate;  // of the valid trials
  int failed = 0;    // trials left out (contact, stuck, time limit)
  double truth = 0.0;
  double prediction = NAN;
  double quantization_bound = NAN;
};

// Returns the summary of each of 'point_count' grid points from its rows.
std::vector<PointSummary> SummarizePoints(const std::vector<SweepRow>& rows, int point_count);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_SWEEP_H_

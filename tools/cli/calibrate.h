// `odolab calibrate radius|separation|umbmark`: the calibration experiments with statistics, as one
// JSON object (--json, key names fixed for scripts) or a readable table.
#ifndef ODOLAB_TOOLS_CLI_CALIBRATE_H_
#define ODOLAB_TOOLS_CLI_CALIBRATE_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "tools/lab/calibration/experiments.h"
#include "tools/lab/calibration/umbmark.h"
#include "tools/lab/calibration/variance_breakdown.h"
#include "tools/lab/cancel.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

struct CalibrateOptions {
  std::string experiment;  // radius | separation | umbmark
  std::string world = "calibration_hall";
  std::string robot = "waffle_pi";
  int trials = 5;
  std::uint64_t seed = 1;
  std::vector<Override> overrides;
  int jobs = 0;  // all cores
  bool json = false;
  RadiusExperimentOptions radius;
  SeparationExperimentOptions separation;
  UmbmarkOptions umbmark;
  bool radius_from_estimate = false;  // separation: r from a radius experiment run first
  bool breakdown = false;             // radius, separation: the variance by error source
  // radius, separation: the lab's arithmetic on a ROS 1 bag instead of simulated trials
  // (tools/lab/calibration/recorded_runs.h): radius.distance_m or separation.turns as measured.
  std::string from_bag;
  std::string sensor_topic = "/sensor_state";
  std::string cmd_topic = "/cmd_vel";
  bool until_rest = false;  // a run ends when the wheels are at rest, not at the zero cmd_vel
  const CancelToken* cancel = nullptr;
};

nlohmann::json RadiusJson(const RadiusResult& result, int trials, std::uint64_t seed);
nlohmann::json SeparationJson(const SeparationResult& result, int trials, std::uint64_t seed);
nlohmann::json UmbmarkJson(const UmbmarkResult& result, const UmbmarkOptions& options,
                           std::uint64_t seed);

nlohmann::json BreakdownJson(const VarianceBreakdown& breakdown);

// The lab's arithmetic on options.from_bag's runs (README "ROS 1"): {"experiment", "source":
// "bag", "bag", "runs": [{"start_s", "end_s", "left_ticks", "right_ticks", "sensor_states",
// "longest_gap_s", "estimate_m"}], "estimate_m" (their mean), ...}. Throws base::InputError for
// a bag without such runs, std::runtime_error when odolab was built without ROS 1.
nlohmann::json CalibrateFromBag(const CalibrateOptions& options, std::ostream& out,
                                std::ostream& log);

// Runs the experiment; writes the JSON object or the table to 'out', progress to 'log'.
// Returns the JSON object either way. Throws base::InputError on bad input.
nlohmann::json RunCalibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_CALIBRATE_H_

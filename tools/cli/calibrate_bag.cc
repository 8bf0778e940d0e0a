// `odolab calibrate radius|separation --from-bag B`: the lab's arithmetic on a recorded bag.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "tools/cli/bag_command.h"
#include "tools/cli/calibrate.h"
#include "tools/cli/run_config.h"
#include "tools/lab/calibration/recorded_runs.h"
#ifdef ODOLAB_HAVE_ROS
#include "tools/ros/bag_file.h"
#endif

namespace odolab::tools {

nlohmann::json CalibrateFromBag(const CalibrateOptions& options, std::ostream& out,
                                std::ostream& log) {
  const bool radius = options.experiment == "radius";
  if (!radius && options.experiment != "separation") {
    throw base::InputError("--from-bag", 0, "", "applies to radius and separation only");
  }
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
#ifndef ODOLAB_HAVE_ROS
  (void)out;
  (void)log;
  (void)setup;
  throw WithoutRos("calibrate --from-bag");
#else
  ros1::CalibrationTopics topics;
  try {
    topics = ros1::ReadCalibrationTopics(options.from_bag, options.sensor_topic, options.cmd_topic);
  } catch (const ros1::BagInputError& e) {
    throw base::InputError("--from-bag", 0, "", e.what());
  }
  std::vector<base::EncoderSample> ticks;
  for (const auto& s : topics.sensor_state) ticks.push_back({s.receive_s, s.left, s.right});
  std::vector<CommandSample> commands;
  for (const auto& c : topics.cmd_vel) {
    commands.push_back({c.receive_s, {c.linear_x, c.angular_z}});
  }
  const RunMotion motion = radius ? RunMotion::kStraight : RunMotion::kTurn;
  const std::vector<RecordedRun> runs = FindRuns(
      ticks, commands, motion, options.until_rest ? RunEnd::kWheelsAtRest : RunEnd::kZeroCommand);
  if (runs.empty()) {
    throw base::InputError(options.from_bag, 0, options.cmd_topic,
                           std::string("no run: no message commands a ") +
                               (radius ? "linear speed" : "yaw rate") +
                               " that a later one sets back to exactly zero");
  }
  const int tpr = setup.robot.encoder.ticks_per_rev;
  const double r_nominal = setup.robot.nominal.wheel_radius;
  nlohmann::json json = {{"experiment", options.experiment},
                         {"source", "bag"},
                         {"bag", options.from_bag},
                         {"sensor_states", topics.sensor_state.size()},
                         {"commands", topics.cmd_vel.size()},
                         {"ticks_per_rev", tpr},
                         {"run_end", options.until_rest ? "wheels_at_rest" : "zero_cmd_vel"},
                         {"odolab_version", OdolabVersion()}};
  if (radius) {
    json["distance_m"] = options.radius.distance_m;
  } else {
    json["turns"] = options.separation.turns;
    json["radius_m"] = r_nominal;
  }
  nlohmann::json rows = nlohmann::json::array();
  double sum = 0.0, sum2 = 0.0;
  for (const RecordedRun& run : runs) {
    const double estimate = radius
                                ? RadiusFromRun(run, options.radius.distance_m, tpr)
                                : SeparationFromRun(run, options.separation.turns, r_nominal, tpr);
    sum += estimate;
    sum2 += estimate * estimate;
    rows.push_back({{"start_s", run.start_s},
                    {"end_s", run.end_s},
                    {"left_ticks", run.left_ticks},
                    {"right_ticks", run.right_ticks},
                    {"sensor_states", run.messages},
                    {"longest_gap_s", run.longest_gap_s},
                    {"estimate_m", estimate}});
  }
  const double n = static_cast<double>(runs.size());
  json["runs"] = rows;
  json["estimate_m"] = sum / n;
  json["std_m"] =
      runs.size() > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1.0))) : 0.0;
  log << options.experiment << ": " << runs.size() << " run(s) in " << options.from_bag << "\n";
  if (options.json) {
    out << json.dump(2) << "\n";
    return json;
  }
  out << (radius ? "Wheel radius" : "Wheel separation") << " from " << options.from_bag << ": "
      << (radius ? "r = 2 x / (dphi_r + dphi_l)" : "b = r (dphi_r - dphi_l) / (2 pi N)") << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RecordedRun& run = runs[i];
    char line[256];
    std::snprintf(line, sizeof line,
                  "  run %zu: t %.2f .. %.2f s, %d /sensor_state (longest gap %.3f s), ticks "
                  "left %lld right %lld -> %.6f m\n",
                  i + 1, run.start_s, run.end_s, run.messages, run.longest_gap_s,
                  static_cast<long long>(run.left_ticks), static_cast<long long>(run.right_ticks),
                  rows[i]["estimate_m"].get<double>());
    out << line;
  }
  char line[160];
  std::snprintf(line, sizeof line, "  estimate %.6f m (%s)\n", sum / n,
                radius ? "x as given by --distance" : "N as given by --turns, r nominal");
  out << line;
  return json;
#endif
}

}  // namespace odolab::tools

// `odolab replay`: an occupancy map from a real laser log (CARMEN, plain or gzipped), scans
// placed at the log's laser poses or at its raw odometry; or from a ROS 1 bag (a TurtleBot3's
// /scan at the odometry of its /sensor_state, /odom or tf: tools/ros/bag_scans.h).
#ifndef ODOLAB_TOOLS_CLI_REPLAY_H_
#define ODOLAB_TOOLS_CLI_REPLAY_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "mapper/grid_plan.h"
#include "tools/lab/cancel.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

struct ReplayOptions {
  std::string log;  // a CARMEN log, or:
  std::string bag;  // a ROS 1 bag
  std::string out_dir;
  double resolution_m = 0.05;
  std::string preset = "default";  // default | lab
  // Readings beyond this are cut to it and treated as no-returns (GMapping's maxUrange): the
  // long tail of an 80 m laser adds little but noise indoors.
  double usable_range_m = 30.0;
  // Whether a no-return (a reading at the log's maximum range: 81.83 in the Intel log) clears the
  // cells up to the usable range. Off: such a reading cannot tell "nothing there" from "no
  // reading". Readings cut to the usable range always clear up to it.
  bool clear_no_returns = false;
  // The no-return range of FLASER / RLASER lines (they carry none); unset: the log's PARAM
  // robot_front_laser_max / robot_rear_laser_max, else CARMEN's 80 m guess.
  std::optional<double> max_range_m;
  // Which line type records the front laser when a log holds it twice (FLASER and ROBOTLASER1
  // lines for the same scans): "auto" (ROBOTLASER1, which carries its own beam geometry and
  // maximum range), "FLASER" or "ROBOTLASER1". RLASER lines (the rear laser) are always used.
  std::string laser = "auto";
  // A log's: "log": the laser poses the log gives (corrected, in the published data sets);
  // "odometry": the log's raw wheel odometry (mapper/carmen_odometry.h), so its drift shows in
  // the map; "scan_matching": each scan matched against the map so far from that odometry
  // (tools/lab/matched_track.h). A bag's: "sensor_state" (wheel odometry from the counters, with
  // the robot preset's nominal wheels and --set), "odom" or "tf". Empty: "log" or "sensor_state".
  std::string poses;
  // A log's: a relations file of the SLAM benchmark (mapper/relations.h) to score the poses by:
  // summary.json's "relative_pose_error".
  std::string relations;
  // A bag's: the robot preset (its nominal wheels, encoder and LiDAR mount) with overrides, and
  // the topics.
  std::string robot = "waffle_pi";
  std::vector<Override> overrides;
  std::string scan_topic = "/scan";
  std::string sensor_topic = "/sensor_state";
  std::string odom_topic = "/odom";
  const CancelToken* cancel = nullptr;  // stops the replay before the next scan
  // The most the map may need (mapper/grid_plan.h): a larger one is refused as bad input before
  // anything is allocated.
  double max_grid_bytes = mapper::kMaxGridBytes;
};

// Writes DIR/map.pgm + map.yaml (map_server), map.png (the lab's colours) and summary.json with
// {"scans", "bounds_m": [xmin, ymin, xmax, ymax] (the extent of the occupied cells),
// "bounds_m_1_to_99_percent" (the same between the 1st and 99th percentiles, robust to a few
// stray hits through windows), "grid_bounds_m" (the whole grid), "hit_consistency",
// "hit_consistency_tol1", ...}: the fraction of beam end points that land on an occupied cell of
// the final map, exactly and within one cell, "laser_streams" (the scan lines of each type),
// "laser_stream" (the front laser's type used), "max_range" (each old-style stream's no-return
// range and its source), "poses", with --poses odometry or scan_matching "odometry_drift" (the
// odometry's laser positions against the log's, and its "source"), with scan_matching
// "scan_matching" (matched, unmatched, score_mean, window, drift), and with --relations
// "relative_pose_error" (relations, used, translation_m and rotation_rad: mean, stddev,
// mean_squared, max). Returns the summary. Throws
// base::InputError on a bad log or option.
nlohmann::json RunReplay(const ReplayOptions& options, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_REPLAY_H_

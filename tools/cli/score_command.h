// `odolab score`: any ROS map_server map (a student's node, Gazebo's SLAM, another package)
// scored against a world's ground truth with the metrics of `odolab map` (README "odolab score").
#ifndef ODOLAB_TOOLS_CLI_SCORE_COMMAND_H_
#define ODOLAB_TOOLS_CLI_SCORE_COMMAND_H_

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "mapper/base/occupancy_values.h"

namespace odolab::tools {

struct ScoreOptions {
  std::string map;  // a map_server YAML, or a ROS 1 bag (FILE.bag) holding the map on:
  std::string map_topic = "/map";  // nav_msgs/OccupancyGrid, its last message
  std::string world;               // a shipped name or a path
  bool align = false;              // first find the rigid transform that fits the map to the truth
  // "world", or "odom": the map is in the odom frame of a run that started at the world's
  // spawn (placed by the spawn pose)
  std::string frame = "world";
  bool json = false;  // the result on stdout as JSON
};

// Scores the map over the whole world (every free and surface cell of the truth: a map that saw
// one room is scored on all), on the truth's grid at the map's resolution, the map resampled onto
// it (moved by the fitted transform with --align). Returns {"map", "world", "odolab_version",
// "alignment": {"searched", "transform": [x, y, yaw], "mean_distance_m"}, "overlap", the metrics
// of metrics.json}. Throws base::InputError on a bad map or world, and when the map does not
// overlap the world.
nlohmann::json RunScore(const ScoreOptions& options, std::ostream& out, std::ostream& log);

// The same for a map in memory ('name' stands for its file in the result and in messages).
nlohmann::json ScoreMap(const base::OccupancyValues& map, const std::string& name,
                        const std::string& world, bool align, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_SCORE_COMMAND_H_

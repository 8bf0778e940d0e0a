#include "tools/cli/score_command.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/map_alignment.h"
#include "mapper/map_metrics.h"
#include "sim/ground_truth_raster.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tools/cli/bag_command.h"
#include "tools/cli/metrics_json.h"
#include "tools/cli/run_config.h"
#include "tools/lab/resolve.h"
#ifdef ODOLAB_HAVE_ROS
#include "tools/ros/bag_map.h"
#endif

namespace odolab::tools {
namespace {

struct Scored {
  nlohmann::json result;
  mapper::MapMetrics metrics;
  std::string world;
  mapper::Alignment alignment;
};

// 'in_odom': the map is in the odom frame of a run that started at the world's spawn (a ROS
// node's map built on the firmware's /odom): placed by the spawn pose unless 'align' searches.
Scored Score(const base::OccupancyValues& map, const std::string& name,
             const std::string& world_name, bool align, std::ostream& log, bool in_odom = false) {
  const sim::WorldSpec world = sim::LoadWorldSpec(ResolveWorld(world_name));
  const sim::WorldGeometry geometry = sim::BuildWorldGeometry(world);
  if (const double cells = sim::RasterCellCount(geometry, map.resolution_m);
      cells > sim::kMaxRasterCells) {
    throw base::InputError(name, 0, "resolution",
                           std::to_string(map.resolution_m) + " m cells make " +
                               std::to_string(static_cast<long long>(cells)) +
                               " cells over this world; at most 25 M");
  }
  const base::OccupancyValues truth = sim::RasterValues(
      sim::RasterizeWorld(geometry, map.resolution_m, {world.spawn.x_m, world.spawn.y_m}));

  mapper::Alignment alignment;
  if (align) {
    log << "aligning " << name << " to " << world.name << "\n";
    alignment = mapper::AlignMap(map, truth);
  } else {
    if (in_odom) alignment.transform = world.spawn;
    alignment.mean_distance_m = mapper::AlignmentCost(map, alignment.transform, truth);
  }
  const base::OccupancyValues estimate = mapper::ResampleMap(map, alignment.transform, truth);
  // The map must say something about the world: known cells over its free or occupied ones.
  std::int64_t known = 0, overlap = 0;
  for (const std::int8_t v : map.data) known += v != base::OccupancyValues::kUnknown;
  for (std::size_t i = 0; i < estimate.data.size(); ++i) {
    overlap += estimate.data[i] != base::OccupancyValues::kUnknown && truth.data[i] >= 0;
  }
  if (overlap == 0) {
    const double res = map.resolution_m;
    char text[320];
    std::snprintf(text, sizeof text,
                  "the map (%lld known cells, x %.2f .. %.2f m, y %.2f .. %.2f m) does not "
                  "overlap the world %s (x %.2f .. %.2f m, y %.2f .. %.2f m)%s",
                  static_cast<long long>(known), map.origin.x_m, map.origin.x_m + map.width * res,
                  map.origin.y_m, map.origin.y_m + map.height * res, world.name.c_str(),
                  truth.origin.x_m, truth.origin.x_m + truth.width * truth.resolution_m,
                  truth.origin.y_m, truth.origin.y_m + truth.height * truth.resolution_m,
                  align ? "" : "; --align finds the transform between them");
    throw base::InputError(name, 0, "", text);
  }
  const mapper::MapMetrics metrics = mapper::CompareMaps(estimate, truth);
  nlohmann::json result = MetricsJson(metrics);
  const base::Pose2& t = alignment.transform;
  result["map"] = name;
  result["world"] = world.name;
  result["odolab_version"] = OdolabVersion();
  result["resolution_m"] = map.resolution_m;
  result["overlap_cells"] = overlap;
  result["alignment"] = {{"searched", align},
                         {"transform", {t.x_m, t.y_m, t.yaw_rad}},
                         {"mean_distance_m", alignment.mean_distance_m}};
  return {std::move(result), metrics, world.name, alignment};
}

// The map_server map, or the last grid of a bag's topic.
base::OccupancyValues LoadMap(const ScoreOptions& options) {
  if (std::filesystem::path(options.map).extension() != ".bag") {
    return base::ReadMapServer(options.map);
  }
#ifdef ODOLAB_HAVE_ROS
  return ReadBagMap(options.map, options.map_topic);
#else
  throw WithoutRos("score --map " + options.map);
#endif
}

}  // namespace

nlohmann::json ScoreMap(const base::OccupancyValues& map, const std::string& name,
                        const std::string& world, bool align, std::ostream& log) {
  return Score(map, name, world, align, log).result;
}

nlohmann::json RunScore(const ScoreOptions& options, std::ostream& out, std::ostream& log) {
  const base::OccupancyValues map = LoadMap(options);
  const Scored scored =
      Score(map, options.map, options.world, options.align, log, options.frame == "odom");
  const nlohmann::json& result = scored.result;
  const mapper::MapMetrics& metrics = scored.metrics;
  const base::Pose2& t = scored.alignment.transform;
  if (options.json) {
    out << result.dump(2) << "\n";
  } else {
    char line[400];
    std::snprintf(line, sizeof line,
                  "%s against %s: occupied F1 (1 cell) %.4f (precision %.4f, recall %.4f), exact "
                  "F1 %.4f, coverage %.4f, free accuracy %.4f, chamfer %.4f m\n",
                  options.map.c_str(), scored.world.c_str(), metrics.occupied_tol1.f1,
                  metrics.occupied_tol1.precision, metrics.occupied_tol1.recall,
                  metrics.occupied.f1, metrics.coverage, metrics.free_accuracy, metrics.chamfer_m);
    out << line;
    if (options.align) {
      std::snprintf(line, sizeof line,
                    "  aligned by (%.4f m, %.4f m, %.4f rad): the map's walls lie %.4f m (mean, "
                    "truncated at 0.5 m) from the truth's\n",
                    t.x_m, t.y_m, t.yaw_rad, scored.alignment.mean_distance_m);
      out << line;
    }
  }
  return result;
}

}  // namespace odolab::tools

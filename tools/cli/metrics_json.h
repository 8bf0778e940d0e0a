// The map scores as JSON, one layout for every output that carries them (metrics.json of
// `odolab map`, maps.json of the demo): see README "Metrics".
#ifndef ODOLAB_TOOLS_CLI_METRICS_JSON_H_
#define ODOLAB_TOOLS_CLI_METRICS_JSON_H_

#include <nlohmann/json.hpp>

#include "mapper/map_metrics.h"

namespace odolab::tools {

// Returns {"occupied": {precision, recall, f1, iou}, "occupied_tol1": {...}, "coverage",
// "free_accuracy", "chamfer_m"}.
nlohmann::json MetricsJson(const mapper::MapMetrics& metrics);

// Returns {"ate_rmse_m", "final_position_error_m"}.
nlohmann::json TrajectoryJson(const mapper::TrajectoryError& error);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_METRICS_JSON_H_

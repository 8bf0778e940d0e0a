#include "tools/cli/metrics_json.h"

namespace odolab::tools {
namespace {

nlohmann::json ScoresJson(const mapper::OccupiedScores& s) {
  return {{"precision", s.precision}, {"recall", s.recall}, {"f1", s.f1}, {"iou", s.iou}};
}

}  // namespace

nlohmann::json MetricsJson(const mapper::MapMetrics& m) {
  return {{"occupied", ScoresJson(m.occupied)},
          {"occupied_tol1", ScoresJson(m.occupied_tol1)},
          {"coverage", m.coverage},
          {"free_accuracy", m.free_accuracy},
          {"chamfer_m", m.chamfer_m}};
}

nlohmann::json TrajectoryJson(const mapper::TrajectoryError& error) {
  return {{"ate_rmse_m", error.ate_rmse_m},
          {"final_position_error_m", error.final_position_error_m}};
}

}  // namespace odolab::tools

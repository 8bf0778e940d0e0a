// A map scored against the ground truth, cell by cell, and a trajectory against the true one.
// Definitions (README "Metrics"):
//
//   The estimate's classes are map_server's: occupied >= 65, free <= 20, otherwise unknown. The
//   truth (same grid) is 100 occupied, 0 free, -1 outside (never observable). The truth's
//   SURFACE is its occupied cells that touch a free cell (8-neighbourhood): what a LiDAR can see.
//   coverage        |estimate known  among truth free or surface| / |truth free or surface|
//   occupied        precision = |estimate occupied on truth occupied| / |estimate occupied|
//                   (truth occupied whether observable or not: a cell inside a wall is right),
//                   recall = |truth surface estimated occupied| / |truth surface|,
//                   F1 = 2PR / (P + R), IoU = PR / (P + R - PR)
//   occupied_tol1   the same, a match counting within one cell (8-neighbourhood)
//   free_accuracy   |estimate free on truth free| / |estimate free on truth free or occupied|
//   chamfer_m       (mean distance from each estimate-occupied cell to the truth surface +
//                    mean distance from each surface cell to the estimate's occupied cells) / 2
#ifndef ODOLAB_MAPPER_MAP_METRICS_H_
#define ODOLAB_MAPPER_MAP_METRICS_H_

#include <cstdint>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/occupancy_values.h"

namespace odolab::mapper {

struct OccupiedScores {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  double iou = 0.0;
};

struct MapMetrics {
  double coverage = 0.0;
  OccupiedScores occupied;
  OccupiedScores occupied_tol1;
  double free_accuracy = 0.0;
  double chamfer_m = 0.0;
  std::int64_t estimate_occupied_cells = 0;
  std::int64_t truth_surface_cells = 0;
};

// Returns the metrics of 'estimate' against 'truth'. With 'observable' (one flag per cell), truth
// cells outside it count as never observable (outside) for coverage, recall and free accuracy:
// a robot that explored one room is not scored on the others. Throws std::invalid_argument unless
// both share width, height, resolution and origin (and 'observable' their size).
MapMetrics CompareMaps(const base::OccupancyValues& estimate, const base::OccupancyValues& truth,
                       const std::vector<std::uint8_t>* observable = nullptr);

struct StampedPose {
  double stamp_s = 0.0;
  base::Pose2 pose;
};

struct TrajectoryError {
  double ate_rmse_m = 0.0;              // root mean square position error over the samples
  double final_position_error_m = 0.0;  // at the last estimate sample
  int samples = 0;
};

// Returns the position error of 'estimate' against 'truth' (both in the map frame, no
// alignment: they start together), the truth interpolated linearly at each estimate stamp;
// estimate samples outside the truth's time span are left out.
TrajectoryError CompareTrajectories(const std::vector<StampedPose>& estimate,
                                    const std::vector<StampedPose>& truth);

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_MAP_METRICS_H_

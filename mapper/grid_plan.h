// GridPlan: the occupancy grid that covers a rectangle of the world (a log's poses and end
// points) at a resolution, and what it would cost in memory, worked out before anything is
// allocated: a log whose poses lie 1.4 km apart (or 1e20 m, past what an int can count) is
// refused with the size it would need, not met by std::bad_alloc after minutes.
#ifndef ODOLAB_MAPPER_GRID_PLAN_H_
#define ODOLAB_MAPPER_GRID_PLAN_H_

#include <cstdint>
#include <string>

#include "mapper/base/pose2.h"

namespace odolab::mapper {

// Bytes per cell of a replay: the grid's float log-odds, the inserter's per-cell scan stamp,
// the trinary values, the PGM and the PNG picture (1 byte each), and the picture's RGB copy.
inline constexpr double kReplayBytesPerCell = 4 + 4 + 1 + 1 + 1 + 3;
// The most a grid (and its pictures) may need: 2 GiB, a laptop's share.
inline constexpr double kMaxGridBytes = 2.0 * (1ull << 30);

struct GridPlan {
  base::Pose2 origin;      // of cell (0, 0)'s corner
  double width_cells = 0;  // whole numbers (doubles, so that no size overflows)
  double height_cells = 0;
  double bytes = 0;        // width x height x kReplayBytesPerCell
  double tiled_cells = 0;  // the cells of the whole 32 x 32 tiles that hold them (an int's worth)
  bool fits = false;       // finite, within int cell counts and limit_bytes
  double limit_bytes = kMaxGridBytes;
  // "a grid of 28060 x 28080 cells of 0.05 m (1403 x 1404 m), which would need 10.3 GiB; at
  // most 2 GiB", and where that fits but its tiles would hold more cells than an int counts, that.
  std::string Describe(double resolution_m) const;
};

// The grid of 'resolution_m' cells over [xmin, xmax] x [ymin, ymax] grown by 'margin_m' on
// every side, its cell edges on whole multiples of the resolution, within 'limit_bytes'. Any inputs
// (inf, NaN, xmin > xmax) give a plan; a plan that does not fit says so.
GridPlan PlanGrid(double xmin, double ymin, double xmax, double ymax, double resolution_m,
                  double margin_m, double limit_bytes = kMaxGridBytes);

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_GRID_PLAN_H_

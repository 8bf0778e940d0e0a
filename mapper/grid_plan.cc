#include "mapper/grid_plan.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "mapper/occupancy_grid.h"

namespace odolab::mapper {

GridPlan PlanGrid(double xmin, double ymin, double xmax, double ymax, double resolution_m,
                  double margin_m, double limit_bytes) {
  GridPlan plan;
  plan.limit_bytes = limit_bytes;
  // Cell edges on whole multiples of the resolution: the grid lines up with the frame's origin
  // (and with a ground truth rasterised from it), whatever the span.
  const auto cells = [&](double span) { return std::ceil(span / resolution_m - 1e-9); };
  plan.origin = {std::floor((xmin - margin_m) / resolution_m + 1e-9) * resolution_m,
                 std::floor((ymin - margin_m) / resolution_m + 1e-9) * resolution_m, 0.0};
  plan.width_cells = cells(xmax + margin_m - plan.origin.x_m);
  plan.height_cells = cells(ymax + margin_m - plan.origin.y_m);
  plan.bytes = plan.width_cells * plan.height_cells * kReplayBytesPerCell;
  const double most = std::numeric_limits<int>::max();
  // The grid's index counts the cells of whole tiles (OccupancyGrid::kTileSide on a side).
  const auto tiled = [](double cells) {
    constexpr double kSide = OccupancyGrid::kTileSide;
    return std::ceil(cells / kSide) * kSide;
  };
  plan.tiled_cells = tiled(plan.width_cells) * tiled(plan.height_cells);
  plan.fits = std::isfinite(plan.origin.x_m) && std::isfinite(plan.origin.y_m) &&
              resolution_m > 0 && plan.width_cells >= 1 && plan.height_cells >= 1 &&
              plan.width_cells <= most && plan.height_cells <= most && plan.tiled_cells <= most &&
              plan.bytes <= limit_bytes;
  return plan;
}

std::string GridPlan::Describe(double resolution_m) const {
  char text[256];
  std::snprintf(text, sizeof text,
                "a grid of %.0f x %.0f cells of %g m (%.4g x %.4g m), which would need %.3g GiB; "
                "at most %.3g GiB",
                width_cells, height_cells, resolution_m, width_cells * resolution_m,
                height_cells * resolution_m, bytes / (1ull << 30), limit_bytes / (1ull << 30));
  std::string described = text;
  if (bytes <= limit_bytes && !(tiled_cells <= std::numeric_limits<int>::max())) {  // the reason
    std::snprintf(text, sizeof text,
                  ", and its tiles would hold %.3g cells, more than an int counts", tiled_cells);
    described += text;
  }
  return described;
}

}  // namespace odolab::mapper

#include "mapper/grid_plan.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace odolab::mapper {

GridPlan PlanGrid(double xmin, double ymin, double xmax, double ymax, double resolution_m,
                  double margin_m, double limit_bytes) {
  GridPlan plan;
  plan.limit_bytes = limit_bytes;
  const double span_x = xmax - xmin + 2 * margin_m;
  const double span_y = ymax - ymin + 2 * margin_m;
  plan.origin = {xmin - margin_m, ymin - margin_m, 0.0};
  plan.width_cells = std::ceil(span_x / resolution_m);
  plan.height_cells = std::ceil(span_y / resolution_m);
  plan.bytes = plan.width_cells * plan.height_cells * kReplayBytesPerCell;
  const double most = std::numeric_limits<int>::max();
  plan.fits = std::isfinite(plan.origin.x_m) && std::isfinite(plan.origin.y_m) &&
              resolution_m > 0 && plan.width_cells >= 1 && plan.height_cells >= 1 &&
              plan.width_cells <= most && plan.height_cells <= most && plan.bytes <= limit_bytes;
  return plan;
}

std::string GridPlan::Describe(double resolution_m) const {
  char text[256];
  std::snprintf(text, sizeof text,
                "a grid of %.0f x %.0f cells of %g m (%.4g x %.4g m), which would need %.3g GiB; "
                "at most %.3g GiB",
                width_cells, height_cells, resolution_m, width_cells * resolution_m,
                height_cells * resolution_m, bytes / (1ull << 30), limit_bytes / (1ull << 30));
  return text;
}

}  // namespace odolab::mapper

#include "mapper/ray_trace.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace odolab::mapper {

// The integer Bresenham of skimage.draw.line (skimage/draw/_draw.pyx, `_line`): swap to make x
// the major axis, step it, and move along the minor axis when the error term turns positive.
void BresenhamLine(const Cell& from, const Cell& to, std::vector<Cell>& out) {
  int x = from.x;
  int y = from.y;
  int dx = std::abs(to.x - from.x);
  int dy = std::abs(to.y - from.y);
  int sx = to.x - from.x > 0 ? 1 : -1;
  int sy = to.y - from.y > 0 ? 1 : -1;
  const bool steep = dy > dx;
  if (steep) {
    std::swap(x, y);
    std::swap(dx, dy);
    std::swap(sx, sy);
  }
  int d = 2 * dy - dx;
  out.reserve(out.size() + dx + 1);
  for (int i = 0; i < dx; ++i) {
    out.push_back(steep ? Cell{y, x} : Cell{x, y});
    while (d >= 0) {
      y += sy;
      d -= 2 * dx;
    }
    x += sx;
    d += 2 * dy;
  }
  out.push_back(to);
}

void TraceRay(double x0, double y0, double x1, double y1, std::vector<Cell>& out) {
  int ix = static_cast<int>(std::floor(x0));
  int iy = static_cast<int>(std::floor(y0));
  const int end_x = static_cast<int>(std::floor(x1));
  const int end_y = static_cast<int>(std::floor(y1));
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Ray parameter t in [0, 1] from start to end; t_max_* is where the next border is crossed.
  const double t_delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
  double t_max_x = dx != 0.0 ? ((dx > 0 ? ix + 1 : ix) - x0) / dx : kInf;
  double t_max_y = dy != 0.0 ? ((dy > 0 ? iy + 1 : iy) - y0) / dy : kInf;
  out.push_back({ix, iy});
  // At most |end - start| steps on each axis; the bound also guards against rounding.
  const int steps = std::abs(end_x - ix) + std::abs(end_y - iy);
  for (int i = 0; i < steps; ++i) {
    if (t_max_x < t_max_y) {
      ix += step_x;
      t_max_x += t_delta_x;
    } else {
      iy += step_y;
      t_max_y += t_delta_y;
    }
    out.push_back({ix, iy});
  }
}

}  // namespace odolab::mapper

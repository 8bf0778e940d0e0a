#include "sim/map_image.h"

#include <map>
#include <utility>

namespace odolab::sim {

std::vector<Aabb> MergeOccupiedCells(const base::OccupancyValues& map) {
  // Open rectangles keyed by their column span [x0, x1); each remembers its first row.
  std::map<std::pair<int, int>, int> open;
  std::vector<Aabb> rects;
  const auto close = [&](int x0, int x1, int y0, int y1) {
    Aabb box;
    box.min = {map.origin.x_m + x0 * map.resolution_m, map.origin.y_m + y0 * map.resolution_m};
    box.max = {map.origin.x_m + x1 * map.resolution_m, map.origin.y_m + y1 * map.resolution_m};
    rects.push_back(box);
  };
  for (int iy = 0; iy <= map.height; ++iy) {
    // This row's runs of occupied cells (none past the last row, which closes everything).
    std::map<std::pair<int, int>, int> next;
    if (iy < map.height) {
      for (int ix = 0; ix < map.width;) {
        if (map.at(ix, iy) != base::OccupancyValues::kOccupied) {
          ++ix;
          continue;
        }
        const int start = ix;
        while (ix < map.width && map.at(ix, iy) == base::OccupancyValues::kOccupied) ++ix;
        const std::pair<int, int> span{start, ix};
        const auto it = open.find(span);
        next[span] = (it != open.end()) ? it->second : iy;
      }
    }
    for (const auto& [span, first_row] : open) {
      if (!next.contains(span)) close(span.first, span.second, first_row, iy);
    }
    open = std::move(next);
  }
  return rects;
}

}  // namespace odolab::sim

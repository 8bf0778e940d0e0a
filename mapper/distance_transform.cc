#include "mapper/distance_transform.h"

#include <cmath>
#include <limits>

namespace odolab::mapper {
namespace {

constexpr double kFar = 1e20;  // "no marked cell" while squared distances are computed

// The lower envelope of parabolas: f is a column (or row) of squared distances, d the result.
void Transform1D(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * static_cast<double>(q - v[k]) + f[v[k]];
  }
}

}  // namespace

std::vector<double> DistanceTransform(const std::vector<std::uint8_t>& marked, int width,
                                      int height) {
  std::vector<double> grid(marked.size());
  bool any = false;
  for (std::size_t i = 0; i < marked.size(); ++i) {
    grid[i] = marked[i] ? 0.0 : kFar;
    any = any || marked[i];
  }
  if (!any) return std::vector<double>(marked.size(), std::numeric_limits<double>::infinity());
  const int longest = std::max(width, height);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  // Columns, then rows.
  f.resize(height);
  d.resize(height);
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[y] = grid[static_cast<std::size_t>(y) * width + x];
    Transform1D(f, d, v, z);
    for (int y = 0; y < height; ++y) grid[static_cast<std::size_t>(y) * width + x] = d[y];
  }
  f.resize(width);
  d.resize(width);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) f[x] = grid[static_cast<std::size_t>(y) * width + x];
    Transform1D(f, d, v, z);
    for (int x = 0; x < width; ++x) grid[static_cast<std::size_t>(y) * width + x] = std::sqrt(d[x]);
  }
  return grid;
}

}  // namespace odolab::mapper

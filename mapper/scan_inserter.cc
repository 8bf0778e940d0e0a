#include "mapper/scan_inserter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "mapper/log_odds.h"
#include "mapper/scan_kernels.h"

namespace odolab::mapper {
namespace {

// The lab's log-odds are plain floats that never saturate in practice; this bound keeps float
// arithmetic finite without ever binding (p = 1 - 4e-44).
constexpr float kUnclamped = 100.0f;

using namespace scan_kernels;  // NOLINT(google-build-using-namespace): the inner loops' parts

}  // namespace

ScanInserterOptions ScanInserterOptions::Default() { return {}; }

ScanInserterOptions ScanInserterOptions::Lab() {
  ScanInserterOptions options;
  options.hit_log_odds = 1.0f;    // ALPHA
  options.miss_log_odds = -1.0f;  // BETA
  options.min_log_odds = -kUnclamped;
  options.max_log_odds = kUnclamped;
  options.obstacle_cells = 3;  // NUM_PTS_OBSTACLE
  options.once_per_scan = false;
  options.clear_no_return = false;
  options.ray_walk = RayWalk::kBresenham;
  return options;
}

ScanInserterOptions ScanInserterOptions::Preset(const std::string& name) {
  if (name == "default") return Default();
  if (name == "lab") return Lab();
  throw std::invalid_argument("unknown mapper preset '" + name + "' (default or lab)");
}

ScanInserter::ScanInserter(const ScanInserterOptions& options) : options_(options) {}

void ScanInserter::Walk(const Beam& beam) {
  cells_.clear();
  if (options_.ray_walk == RayWalk::kExact) {
    TraceRay(beam.x0, beam.y0, beam.x1, beam.y1, cells_);
  } else {
    BresenhamLine({beam.ix0, beam.iy0}, {beam.ix1, beam.iy1}, cells_);
  }
}

void ScanInserter::PrepareScan(const base::LaserScan& scan, const base::Pose2& sensor,
                               const OccupancyGrid& grid, const base::Pose2* sensor_end) {
  const std::size_t cell_count = grid.index_count();
  if (stamp_.size() != cell_count) {
    stamp_ = ZeroPages<std::uint32_t>(cell_count, grid.storage());
    scan_id_ = 0;
  }
  if (++scan_id_ == 0) {  // wrapped: start the stamps afresh
    stamp_.Zero();
    scan_id_ = 1;
  }
  const int n = static_cast<int>(scan.ranges_m.size());
  // Beam directions in the sensor frame, computed once per scan geometry: a scan then costs one
  // rotation per beam instead of two trigonometric calls.
  if (static_cast<int>(local_cos_.size()) != n || cached_angle_min_ != scan.angle_min_rad ||
      cached_increment_ != scan.angle_increment_rad) {
    local_cos_.resize(n);
    local_sin_.resize(n);
    for (int i = 0; i < n; ++i) {
      const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
      local_cos_[i] = std::cos(a);
      local_sin_[i] = std::sin(a);
    }
    cached_angle_min_ = scan.angle_min_rad;
    cached_increment_ = scan.angle_increment_rad;
  }
  const double yaw_change =
      sensor_end ? base::WrapAngle(sensor_end->yaw_rad - sensor.yaw_rad) : 0.0;
  double c = std::cos(sensor.yaw_rad);
  double s = std::sin(sensor.yaw_rad);
  const int past_hit_cells =
      options_.obstacle_side == ObstacleSide::kPastHit ? options_.obstacle_cells - 1 : 0;
  // The beams written in place (a vector's capacity test per push showed in the profile).
  beams_.resize(n);
  int used = 0;
  // Without de-skew every beam starts at the sensor: its place in the grid once for all.
  const bool skewed = sensor_end != nullptr && n > 1;
  double grid_x0 = 0.0, grid_y0 = 0.0;
  grid.ToGrid(sensor.x_m, sensor.y_m, grid_x0, grid_y0);
  const int cell_x0 = FloorToInt(grid_x0), cell_y0 = FloorToInt(grid_y0);
  // Whether beam i is used (a return, or a no-return that clears), its kind and length.
  const auto usable = [&](int i, bool& hit, double& length) {
    const float r = scan.ranges_m[i];
    hit = base::IsReturn(r, scan);
    if (!hit && !(options_.clear_no_return && base::IsNothingWithinRange(r, scan))) return false;
    length = hit ? r : scan.range_max_m;
    return true;
  };
  if (!skewed && past_hit_cells == 0) {
    // Every beam from the sensor, none lengthened: their usable ones listed, then their ends
    // placed together (scan_kernels::PlaceBeamEnds, this loop's arithmetic below, several beams
    // at a time where the CPU can).
    place_cos_.resize(n);
    place_sin_.resize(n);
    place_length_.resize(n);
    place_hit_.resize(n);
    int m = 0;
    for (int i = 0; i < n; ++i) {
      bool hit = false;
      double length = 0.0;
      if (!usable(i, hit, length)) continue;
      place_cos_[m] = local_cos_[i];
      place_sin_[m] = local_sin_[i];
      place_length_[m] = length;
      place_hit_[m++] = hit;
    }
    place_x_.resize(m);
    place_y_.resize(m);
    place_ix_.resize(m);
    place_iy_.resize(m);
    const scan_kernels::BeamEnds ends{c,
                                      s,
                                      sensor.x_m,
                                      sensor.y_m,
                                      grid.cos_yaw(),
                                      grid.sin_yaw(),
                                      grid.origin().x_m,
                                      grid.origin().y_m,
                                      grid.resolution_m()};
    scan_kernels::PlaceBeamEnds(ends, place_cos_.data(), place_sin_.data(), place_length_.data(), m,
                                place_x_.data(), place_y_.data(), place_ix_.data(),
                                place_iy_.data());
    beams_.resize(m);
    for (int k = 0; k < m; ++k) {
      Beam& beam = beams_[k];
      beam.hit = place_hit_[k];
      beam.x0 = grid_x0;
      beam.y0 = grid_y0;
      beam.x1 = place_x_[k];
      beam.y1 = place_y_[k];
      beam.ix0 = cell_x0;
      beam.iy0 = cell_y0;
      beam.ix1 = place_ix_[k];
      beam.iy1 = place_iy_[k];
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    bool hit = false;
    double length = 0.0;
    if (!usable(i, hit, length)) continue;
    double x = sensor.x_m;
    double y = sensor.y_m;
    if (skewed) {
      // De-skew: the pose interpolated at this beam's share of the revolution.
      const double f = static_cast<double>(i) / (n - 1);
      x += f * (sensor_end->x_m - sensor.x_m);
      y += f * (sensor_end->y_m - sensor.y_m);
      c = std::cos(sensor.yaw_rad + f * yaw_change);
      s = std::sin(sensor.yaw_rad + f * yaw_change);
    }
    const double dx = c * local_cos_[i] - s * local_sin_[i];
    const double dy = s * local_cos_[i] + c * local_sin_[i];
    Beam beam;
    beam.hit = hit;
    if (skewed) {
      grid.ToGrid(x, y, beam.x0, beam.y0);
    } else {
      beam.x0 = grid_x0;
      beam.y0 = grid_y0;
    }
    grid.ToGrid(x + length * dx, y + length * dy, beam.x1, beam.y1);
    if (hit && past_hit_cells > 0) {
      // Lengthen the beam by whole cells along its major axis (in grid units), so that the end
      // cell moves exactly 'past_hit_cells' cells along that axis.
      const double gx = beam.x1 - beam.x0;
      const double gy = beam.y1 - beam.y0;
      const double major = std::max(std::abs(gx), std::abs(gy));
      if (major > 0.0) {
        const double scale = past_hit_cells / major;
        beam.x1 += gx * scale;
        beam.y1 += gy * scale;
      }
    }
    beam.ix0 = skewed ? FloorToInt(beam.x0) : cell_x0;
    beam.iy0 = skewed ? FloorToInt(beam.y0) : cell_y0;
    beam.ix1 = FloorToInt(beam.x1);
    beam.iy1 = FloorToInt(beam.y1);
    beams_[used++] = beam;
  }
  beams_.resize(used);
}

void ScanInserter::InsertReference(const base::LaserScan& scan, const base::Pose2& sensor,
                                   OccupancyGrid& grid, const base::Pose2* sensor_end) {
  PrepareScan(scan, sensor, grid, sensor_end);
  const int k = options_.obstacle_cells;
  const auto update = [&](const Cell& cell, float delta, bool dedupe) {
    if (!grid.Contains(cell.x, cell.y)) return;
    const int index = grid.Index(cell.x, cell.y);
    if (dedupe) {
      if (stamp_[index] == scan_id_) return;
      stamp_[index] = scan_id_;
    }
    grid.Update(index, delta);
    ++cell_updates_;
  };
  if (options_.once_per_scan) {
    // Occupied first, so that a cell some beam ends in is never freed by another in this scan.
    for (const Beam& beam : beams_) {
      if (!beam.hit) continue;
      Walk(beam);
      const int first = std::max(0, static_cast<int>(cells_.size()) - k);
      for (std::size_t c = first; c < cells_.size(); ++c)
        update(cells_[c], options_.hit_log_odds, true);
    }
    for (const Beam& beam : beams_) {
      Walk(beam);
      const int free_end = beam.hit ? std::max(0, static_cast<int>(cells_.size()) - k)
                                    : static_cast<int>(cells_.size());
      for (int c = 0; c < free_end; ++c) update(cells_[c], options_.miss_log_odds, true);
    }
    return;
  }
  // Beam by beam, as the lab's ray_trace_update: free cells first, then the obstacle cells.
  for (const Beam& beam : beams_) {
    Walk(beam);
    const int free_end = beam.hit ? std::max(0, static_cast<int>(cells_.size()) - k)
                                  : static_cast<int>(cells_.size());
    for (int c = 0; c < free_end; ++c) update(cells_[c], options_.miss_log_odds, false);
    for (std::size_t c = free_end; c < cells_.size(); ++c) {
      update(cells_[c], options_.hit_log_odds, false);
    }
  }
}

// The walks of TraceRay and BresenhamLine (same arithmetic, so the same cells), visiting the
// beam's 'count' cells in order without collecting them: the first 'free_count' get the miss
// update, the rest the hit update. Branch-free where the branch would be a coin toss (which
// border comes next; whether a cell was already updated in this scan), on the cells'
// coordinates (each placed by OccupancyGrid::Index), with bounds checks only for a beam that
// leaves the grid.
template <bool kDedupe>
void ScanInserter::UpdateCells(const Beam& beam, int count, int free_count, bool hits_only,
                               OccupancyGrid& grid) {
  if (count <= 0) return;
  const int w = grid.width();
  const int h = grid.height();
  float* log_odds = grid.log_odds_data();
  const float lo = grid.min_log_odds();
  const float hi = grid.max_log_odds();
  const float miss = options_.miss_log_odds;
  const float hit = options_.hit_log_odds;
  const std::uint32_t id = scan_id_;
  std::uint32_t* stamp = stamp_.data();
  std::int64_t updates = 0;
  const int x0 = beam.ix0;
  const int y0 = beam.iy0;
  const int x1 = beam.ix1;
  const int y1 = beam.iy1;
  const bool checked = !Inside(beam, grid);
  // A beam wholly inside the grid (nearly all of them) walks with no checks, its free and hit
  // cells in two loops.
  if (!checked) {
    const Lane lo_v = SetLane(lo);
    const Lane hi_v = SetLane(hi);
    const auto apply = [&, lo_v, hi_v](int index, float delta) {
      Lane delta_v = SetLane(delta);
      if constexpr (kDedupe) {
        const bool fresh = stamp[index] != id;
        stamp[index] = id;
        delta_v = KeepIf(fresh, delta_v);
        updates += fresh;
      }
      AddClamped(log_odds + index, delta_v, lo_v, hi_v);
    };
    const int first = hits_only ? std::min(free_count, count) : 0;
    if constexpr (!kDedupe) updates += count - first;
    if (options_.ray_walk == RayWalk::kExact) {
      ExactWalk walk(beam.x0, beam.y0, beam.x1, beam.y1, x0, y0, kCoordinates);
      const auto index = [&] { return UnpackedIndex(grid, walk.index); };
      int i = 0;
      for (; i < first; ++i) walk.Step();
      const int free_end = std::min(free_count, count);
      for (; i < free_end; ++i) {
        apply(index(), miss);
        if (i + 1 < count) walk.Step();
      }
      for (; i < count; ++i) {
        apply(index(), hit);
        if (i + 1 < count) walk.Step();
      }
    } else {
      int ddx = std::abs(x1 - x0), ddy = std::abs(y1 - y0);
      const bool steep = ddy > ddx;
      const int sx = x1 - x0 > 0 ? 1 : -1, sy = y1 - y0 > 0 ? 1 : -1;
      // The walk along its major axis 'a' (x, or y if steep), the minor 'm' following.
      int a0 = x0, sa = sx, m0 = y0, sm = sy;
      if (steep) {
        std::swap(ddx, ddy);
        a0 = y0, sa = sy, m0 = x0, sm = sx;
      }
      // After i major steps the walk has made m_i = floor((2 ddy i + ddx) / (2 ddx)) =
      // floor(i ddy / ddx + 1/2) minor steps (the error-term loop's count, end cell included:
      // m_ddx = ddy). In 32.32 fixed point with the slope rounded up, i ddy / ddx + 1/2 is off by
      // less than ddx 2^-32 < 1 / (2 ddx) while 2 ddx^2 < 2^32, less than its distance to the next
      // integer: the floor is exact (checked against the loop for every ddx <= 1500 and samples
      // up to 46,000). Each cell then follows from a 1-cycle add, not the loop's 4-cycle chain.
      const int free_end = std::min(free_count, count);
      // Each cell's place: the major coordinate's part of its index plus the minor's, each looked
      // up in the grid's table for its axis.
      const int* major_parts = steep ? grid.row_parts() : grid.column_parts();
      const int* minor_parts = steep ? grid.column_parts() : grid.row_parts();
      int i = 0;
      if (ddx < 46341) {
        const std::uint64_t slope =
            ddx > 0 ? ((static_cast<std::uint64_t>(ddy) << 32) + ddx - 1) / ddx : 0;
        std::uint64_t acc = std::uint64_t{1} << 31;  // the + 1/2
        const int* along = major_parts + a0;         // the start plus i major steps
        const int* across = minor_parts + m0;
        // (A walk's pointer ends a step past its last cell: the tables have a spare at each end.)
        const auto cell = [&] { return *along + across[static_cast<int>(acc >> 32) * sm]; };
        for (; i < first; ++i, along += sa, acc += slope) {
        }
        for (; i < free_end; ++i, along += sa, acc += slope) apply(cell(), miss);
        for (; i < count; ++i, along += sa, acc += slope) apply(cell(), hit);
      } else {
        int d = 2 * ddy - ddx;
        int along = a0, across = m0;
        // The last cell is the end cell, as BresenhamLine.
        const int end_index = grid.Index(x1, y1);
        const int two_ddx = 2 * ddx, two_ddy = 2 * ddy;
        const auto step = [&] {
          const int move_minor = ~(d >> 31);  // all ones if d >= 0: a mask, never a branch
          across += sm & move_minor;
          along += sa;
          d += two_ddy - (two_ddx & move_minor);
        };
        const auto cell = [&](int j) {
          return j == ddx ? end_index : major_parts[along] + minor_parts[across];
        };
        for (; i < first; ++i) step();
        for (; i < free_end; ++i) {
          apply(cell(i), miss);
          step();
        }
        for (; i < count; ++i) {
          apply(cell(i), hit);
          step();
        }
      }
    }
    cell_updates_ += updates;
    return;
  }
  const auto visit = [&](int ix, int iy, int i) {
    if (checked && (ix < 0 || iy < 0 || ix >= w || iy >= h)) return;
    if (hits_only && i < free_count) return;  // monotone in i: well predicted
    const int index = grid.Index(ix, iy);
    float delta = i < free_count ? miss : hit;
    if constexpr (kDedupe) {
      const bool fresh = stamp[index] != id;
      stamp[index] = id;
      delta = fresh ? delta : 0.0f;
      updates += fresh;
    } else {
      ++updates;
    }
    log_odds[index] = OccupancyGrid::Known(std::min(std::max(log_odds[index] + delta, lo), hi));
  };
  if (options_.ray_walk == RayWalk::kExact) {
    int ix = x0;
    int iy = y0;
    const double dx = beam.x1 - beam.x0;
    const double dy = beam.y1 - beam.y0;
    const int step_x = dx > 0 ? 1 : -1;
    const int step_y = dy > 0 ? 1 : -1;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double t_delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
    const double t_delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
    double t_max_x = dx != 0.0 ? ((dx > 0 ? ix + 1 : ix) - beam.x0) / dx : kInf;
    double t_max_y = dy != 0.0 ? ((dy > 0 ? iy + 1 : iy) - beam.y0) / dy : kInf;
    visit(ix, iy, 0);
    for (int i = 1; i < count; ++i) {
      const bool across_x = t_max_x < t_max_y;
      ix += across_x ? step_x : 0;
      iy += across_x ? 0 : step_y;
      t_max_x += across_x ? t_delta_x : 0.0;
      t_max_y += across_x ? 0.0 : t_delta_y;
      visit(ix, iy, i);
    }
  } else {
    int x = x0, y = y0;
    int ddx = std::abs(x1 - x0), ddy = std::abs(y1 - y0);
    int sx = x1 - x0 > 0 ? 1 : -1, sy = y1 - y0 > 0 ? 1 : -1;
    const bool steep = ddy > ddx;
    if (steep) {
      std::swap(x, y);
      std::swap(ddx, ddy);
      std::swap(sx, sy);
    }
    int d = 2 * ddy - ddx;
    const int last = std::min(count, ddx);
    for (int i = 0; i < last; ++i) {
      if (steep) {
        visit(y, x, i);
      } else {
        visit(x, y, i);
      }
      // The minor axis moves at most once per major step (ddy <= ddx), so skimage's
      // "while (d >= 0)" is an "if", written without a branch.
      const bool minor = d >= 0;
      y += minor ? sy : 0;
      d -= minor ? 2 * ddx : 0;
      x += sx;
      d += 2 * ddy;
    }
    if (count > ddx) visit(x1, y1, ddx);  // the end cell, as BresenhamLine appends it
  }
  cell_updates_ += updates;
}

void ScanInserter::MissTwoExactWalks(const Beam& a, int count_a, const Beam& b, int count_b,
                                     OccupancyGrid& grid) {
  float* log_odds = grid.log_odds_data();
  std::uint32_t* stamp = stamp_.data();
  const std::uint32_t id = scan_id_;
  const Lane miss = SetLane(options_.miss_log_odds);
  const Lane lo = SetLane(grid.min_log_odds());
  const Lane hi = SetLane(grid.max_log_odds());
  std::int64_t updates = 0;
  // UpdateCells' dedupe update: the miss if the cell is fresh in this scan, else nothing.
  const auto apply = [&](std::int64_t packed) {
    updates += AddOncePerScan(log_odds, stamp, id, UnpackedIndex(grid, packed), miss, lo, hi);
  };
  ExactWalk wa(a.x0, a.y0, a.x1, a.y1, a.ix0, a.iy0, kCoordinates);
  ExactWalk wb(b.x0, b.y0, b.x1, b.y1, b.ix0, b.iy0, kCoordinates);
  const int both = std::min(count_a, count_b);
  int i = 0;
  for (; i < both; ++i) {  // a step past a walk's last cell is harmless: its index is not used
    apply(wa.index);
    wa.Step();
    apply(wb.index);
    wb.Step();
  }
  for (int j = i; j < count_a; ++j) {
    apply(wa.index);
    wa.Step();
  }
  for (int j = i; j < count_b; ++j) {
    apply(wb.index);
    wb.Step();
  }
  cell_updates_ += updates;
}

bool ScanInserter::InsertByMarks(OccupancyGrid& grid) {
  if (!options_.once_per_scan || options_.ray_walk != RayWalk::kExact || beams_.empty()) {
    return false;
  }
  // The box of the beams' ends (without a test per beam: every beam lies inside the grid if the
  // box does).
  // Each beam's free cells (all but the obstacle cells of a return) counted on the way.
  const int k = options_.obstacle_cells;
  int min_x = beams_[0].ix0, max_x = min_x, min_y = beams_[0].iy0, max_y = min_y;
  std::int64_t walked = 0;
  free_counts_.resize(beams_.size());
  for (std::size_t b = 0; b < beams_.size(); ++b) {
    const Beam& beam = beams_[b];
    min_x = std::min({min_x, beam.ix0, beam.ix1});
    max_x = std::max({max_x, beam.ix0, beam.ix1});
    min_y = std::min({min_y, beam.iy0, beam.iy1});
    max_y = std::max({max_y, beam.iy0, beam.iy1});
    const int n = CellCount(beam);
    walked += n;
    free_counts_[b] = beam.hit ? std::max(0, n - k) : n;
  }
  if (min_x < 0 || min_y < 0 || max_x >= grid.width() || max_y >= grid.height()) return false;
  // The box is read once in the second pass: worth it while it is not much larger than the
  // cells walked (a 3.5 m scan at 5 cm: 141 x 141 cells against about 15,000 walked).
  // Its columns widened to multiples of 8 (within the grid), so that the raster pass takes each
  // row in whole groups of 4 or 8 cells, never a cell at a time.
  min_x &= ~7;
  max_x = std::min(((max_x + 8) & ~7) - 1, grid.width() - 1);
  const int box_w = max_x - min_x + 1;
  const int box_h = max_y - min_y + 1;
  const std::int64_t box = static_cast<std::int64_t>(box_w) * box_h;
  if (box > 4 * walked) return false;
  const int stride = box_w;
  const std::size_t bytes = static_cast<std::size_t>(stride) * box_h;
  if (marks_.size() < bytes + 1) marks_.resize(bytes + 1, 0);  // and a spare byte for idle lanes
  std::uint8_t* marks = marks_.data();
  const auto local = [&](int ix, int iy) { return (iy - min_y) * stride + (ix - min_x); };
  const auto walk_of = [&](const Beam& b) {
    ExactWalk walk(b.x0, b.y0, b.x1, b.y1, b.ix0, b.iy0, stride);
    walk.index = local(b.ix0, b.iy0);
    return walk;
  };
  // The free cells, several walks at a time (each border choice waits on the last, so one walk
  // alone would leave the core idle), their states computed together first.
  {
    // Longest first (scan_kernels::LongestFirst: 277 -> 116 rounds a scan on the benchmark's,
    // simulated). Every walk marks the same value, so the order leaves the map as it was.
    const int n = static_cast<int>(beams_.size());
    places_.resize(n);
    const int walks = LongestFirst(free_counts_.data(), n, by_count_, places_.data());
    starts_.resize(walks);
    walk_counts_.resize(walks);
    std::int64_t visits = 0;
    for (int b = 0; b < n; ++b) {
      visits += free_counts_[b];
      if (places_[b] < 0) continue;
      const Beam& beam = beams_[b];
      starts_[places_[b]] = {
          beam.x0, beam.y0, beam.x1, beam.y1, beam.ix0, beam.iy0, local(beam.ix0, beam.iy0)};
      walk_counts_[places_[b]] = free_counts_[b];
    }
    cell_visits_ += visits;
    walks_.resize(walks);
    StartExactWalks(starts_.data(), static_cast<int>(starts_.size()), stride, walks_.data());
    const int idle = static_cast<int>(bytes);  // a spare byte past the box
    std::size_t next = 0;
    MarkExactWalks(marks, idle, 1, [&](ExactWalk& walk, int& count) {
      if (next == walks_.size()) return false;
      walk = walks_[next];
      count = walk_counts_[next];
      ++next;
      return true;
    });
    marks[idle] = 0;
  }
  // The obstacle cells, after: occupied wins.
  for (const Beam& beam : beams_) {
    if (!beam.hit) continue;
    if (k == 1) {
      cell_visits_ += 1;
      marks[local(beam.ix1, beam.iy1)] = 2;
      continue;
    }
    const int n = CellCount(beam);
    cell_visits_ += n;
    ExactWalk walk = walk_of(beam);
    for (int i = 0; i < n; ++i) {
      if (i >= n - k) marks[walk.index] = 2;
      if (i + 1 < n) walk.Step();
    }
  }
  // Each marked cell once, clearing the map behind.
  const Lane delta[3] = {SetLane(0.0f), SetLane(options_.miss_log_odds),
                         SetLane(options_.hit_log_odds)};
  cell_updates_ += ApplyMarkedBox(grid, marks, min_x, min_y, box_w, box_h, delta);
  ++scans_by_marks_;
  return true;
}

void ScanInserter::Insert(const base::LaserScan& scan, const base::Pose2& sensor,
                          OccupancyGrid& grid, const base::Pose2* sensor_end) {
  PrepareScan(scan, sensor, grid, sensor_end);
  const int k = options_.obstacle_cells;
  if (InsertByMarks(grid)) return;
  if (options_.once_per_scan) {
    // Occupied first: with one obstacle cell it is the end cell itself, no walk needed.
    for (const Beam& beam : beams_) {
      if (!beam.hit) continue;
      cell_visits_ += k == 1 ? 1 : CellCount(beam);
      if (k == 1) {
        Beam end = beam;
        end.x0 = beam.x1;
        end.y0 = beam.y1;
        end.ix0 = beam.ix1;
        end.iy0 = beam.iy1;
        UpdateCells<true>(end, 1, 0, /*hits_only=*/true, grid);
      } else {
        const int n = CellCount(beam);
        UpdateCells<true>(beam, n, std::max(0, n - k), /*hits_only=*/true, grid);
      }
    }
    // The free cells. Every update of this pass is the same miss, once per cell, so the beams
    // may be walked in any order: two at a time where both are exact walks inside the grid,
    // which hides the walk's latency (each border choice waits on the last).
    const int pending_none = -1;
    int pending = pending_none, pending_count = 0;
    for (int b = 0; b < static_cast<int>(beams_.size()); ++b) {
      const Beam& beam = beams_[b];
      const int n = CellCount(beam);
      const int free_count = beam.hit ? std::max(0, n - k) : n;
      cell_visits_ += free_count;
      if (options_.ray_walk != RayWalk::kExact || free_count <= 0 || !Inside(beam, grid)) {
        UpdateCells<true>(beam, free_count, free_count, /*hits_only=*/false, grid);
      } else if (pending == pending_none) {
        pending = b;
        pending_count = free_count;
      } else {
        MissTwoExactWalks(beams_[pending], pending_count, beam, free_count, grid);
        pending = pending_none;
      }
    }
    if (pending != pending_none) {
      UpdateCells<true>(beams_[pending], pending_count, pending_count, false, grid);
    }
    return;
  }
  for (const Beam& beam : beams_) {
    const int n = CellCount(beam);
    cell_visits_ += n;
    UpdateCells<false>(beam, n, beam.hit ? std::max(0, n - k) : n, /*hits_only=*/false, grid);
  }
}

}  // namespace odolab::mapper

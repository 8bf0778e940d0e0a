#include "sim/ray_caster.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sim/lane_pair.h"

namespace odolab::sim {

RayCaster::RayCaster(const WorldGeometry& geometry, double cell_size_m, double beam_range_m)
    : polygons_(geometry.polygons), cell_size_(cell_size_m), beam_range_m_(beam_range_m) {
  // The grid covers the world bounds and every solid, so no primitive lies outside it.
  Aabb extent = geometry.bounds;
  for (const Polygon& polygon : geometry.polygons) {
    extent.Extend(BoundsOf(polygon));
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2& a = polygon[i];
      const Vec2 e = polygon[(i + 1) % polygon.size()] - a;
      segments_.push_back({a.x(), a.y(), e.x(), e.y()});
    }
  }
  for (const Disc& disc : geometry.discs) {
    extent.Extend(disc.bounds());
    circles_.push_back({disc.center.x(), disc.center.y(), disc.radius_m * disc.radius_m});
  }
  origin_x_ = extent.min.x();
  origin_y_ = extent.min.y();
  // At most kMaxCells cells: a large world gets larger cells (slower casts, bounded memory)
  // rather than gigabytes of empty ones. The shipped worlds stay far below it.
  constexpr double kMaxCells = 1 << 20;
  const double area = (extent.max.x() - origin_x_) * (extent.max.y() - origin_y_);
  cell_size_ = std::max(cell_size_, std::sqrt(area / kMaxCells));
  nx_ = std::max(1, static_cast<int>(std::ceil((extent.max.x() - origin_x_) / cell_size_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((extent.max.y() - origin_y_) / cell_size_)));
  inv_cell_size_ = 1.0 / cell_size_;
  if (beam_range_m_ > 0.0) {
    const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
    sector_cells_ = std::make_unique<std::atomic<const SectorCell*>[]>(cells);
    for (std::size_t c = 0; c < cells; ++c) sector_cells_[c].store(nullptr);
  }

  // A primitive goes into every cell it touches, with cells grown by kCellSlackM so that one lying
  // on (or within rounding of) a cell border lands in both neighbours: the traversal may then be
  // off by an ulp about which cell a point is in without missing a hit. The candidate range is
  // grown by a cell for the same reason; the exact test decides.
  constexpr double kCellSlackM = 1e-9;
  const auto cell_box = [&](int ix, int iy, Vec2& lo, Vec2& hi) {
    lo = Vec2(origin_x_ + ix * cell_size_, origin_y_ + iy * cell_size_) -
         Vec2::Constant(kCellSlackM);
    hi = lo + Vec2::Constant(cell_size_ + 2 * kCellSlackM);
  };

  // Bucket the boundary primitives by the cells they touch.
  std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>(nx_) * ny_);
  std::vector<std::vector<std::uint32_t>> solid_buckets(buckets.size());
  const auto add_to_cells = [&](const Aabb& box, const auto& touches, std::uint32_t item,
                                std::vector<std::vector<std::uint32_t>>& to) {
    int x0, y0, x1, y1;
    CellRange(box, x0, y0, x1, y1);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        Vec2 lo, hi;
        cell_box(ix, iy, lo, hi);
        if (touches(lo, hi)) to[CellIndex(ix, iy)].push_back(item);
      }
    }
  };
  for (std::uint32_t s = 0; s < segments_.size(); ++s) {
    const Segment& seg = segments_[s];
    const Vec2 a(seg.ax, seg.ay);
    const Vec2 b(seg.ax + seg.ex, seg.ay + seg.ey);
    add_to_cells(
        BoundsOf({a, b}),
        [&](const Vec2& lo, const Vec2& hi) { return SegmentTouchesBox(a, b, lo, hi); }, s,
        buckets);
  }
  for (std::uint32_t c = 0; c < circles_.size(); ++c) {
    const Disc& disc = geometry.discs[c];
    const auto touches = [&](const Vec2& lo, const Vec2& hi) {
      return CircleTouchesBox(disc.center, disc.radius_m, lo, hi);
    };
    add_to_cells(disc.bounds(), touches, c | kCircleBit, buckets);
    add_to_cells(disc.bounds(), touches, c | kCircleBit, solid_buckets);
  }
  for (std::uint32_t p = 0; p < polygons_.size(); ++p) {
    add_to_cells(
        BoundsOf(polygons_[p]), [](const Vec2&, const Vec2&) { return true; }, p, solid_buckets);
  }
  const auto compress = [](const std::vector<std::vector<std::uint32_t>>& in,
                           std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& items) {
    begin.assign(in.size() + 1, 0);
    for (std::size_t c = 0; c < in.size(); ++c) {
      begin[c + 1] = begin[c] + static_cast<std::uint32_t>(in[c].size());
    }
    items.reserve(begin.back());
    for (const auto& bucket : in) items.insert(items.end(), bucket.begin(), bucket.end());
  };
  compress(buckets, cell_begin_, items_);
  compress(solid_buckets, solid_begin_, solids_);

  // A cell no boundary touches lies wholly inside a solid or wholly outside all, and so do its
  // 4-neighbours that no boundary touches (the way between their centres crosses none): one test
  // per such region answers IsInsideSolid for all its cells.
  cell_side_.assign(buckets.size(), kSideMixed);
  for (int start = 0; start < static_cast<int>(buckets.size()); ++start) {
    if (!buckets[start].empty() || cell_side_[start] != kSideMixed) continue;
    const double cx = origin_x_ + (start % nx_ + 0.5) * cell_size_;
    const double cy = origin_y_ + (start / nx_ + 0.5) * cell_size_;
    cell_side_[start] = IsInsideSolidByTest({cx, cy}) ? kSideSolid : kSideClear;
    std::vector<int> stack = {start};
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx_index = c % nx_;
      const int cy_index = c / nx_;
      const int neighbours[4][2] = {{cx_index - 1, cy_index},
                                    {cx_index + 1, cy_index},
                                    {cx_index, cy_index - 1},
                                    {cx_index, cy_index + 1}};
      for (const auto& [x, y] : neighbours) {
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        const int n = CellIndex(x, y);
        if (!buckets[n].empty() || cell_side_[n] != kSideMixed) continue;
        cell_side_[n] = cell_side_[start];
        stack.push_back(n);
      }
    }
  }

  // Chebyshev distance (in cells, capped) from each cell to the nearest cell holding a primitive:
  // a multi-source breadth-first search over the 8-neighbourhood.
  empty_skip_.assign(buckets.size(), kMaxSkip);
  std::vector<int> frontier;
  for (int c = 0; c < static_cast<int>(buckets.size()); ++c) {
    if (!buckets[c].empty()) {
      empty_skip_[c] = 0;
      frontier.push_back(c);
    }
  }
  for (int distance = 1; distance < kMaxSkip && !frontier.empty(); ++distance) {
    std::vector<int> next;
    for (const int c : frontier) {
      const int cx = c % nx_;
      const int cy = c / nx_;
      for (int ny = std::max(0, cy - 1); ny <= std::min(ny_ - 1, cy + 1); ++ny) {
        for (int nx = std::max(0, cx - 1); nx <= std::min(nx_ - 1, cx + 1); ++nx) {
          const int n = CellIndex(nx, ny);
          if (empty_skip_[n] > distance) {
            empty_skip_[n] = static_cast<std::uint8_t>(distance);
            next.push_back(n);
          }
        }
      }
    }
    frontier = std::move(next);
  }
}

void RayCaster::CellRange(const Aabb& box, int& x0, int& y0, int& x1, int& y1) const {
  const auto index = [&](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_size_)), 0, n - 1);
  };
  x0 = std::max(0, index(box.min.x(), origin_x_, nx_) - 1);
  y0 = std::max(0, index(box.min.y(), origin_y_, ny_) - 1);
  x1 = std::min(nx_ - 1, index(box.max.x(), origin_x_, nx_) + 1);
  y1 = std::min(ny_ - 1, index(box.max.y(), origin_y_, ny_) + 1);
}

RayCaster::~RayCaster() {
  if (sector_cells_ == nullptr) return;
  for (std::size_t c = 0, n = static_cast<std::size_t>(nx_) * ny_; c < n; ++c) {
    delete sector_cells_[c].load();
  }
}

namespace {

// The traversal's and the sector lists' one test of a circle (centre, squared radius) and of a
// segment (start, end - start), so that both give the same bits (CastFan spells out the same
// arithmetic with its per-primitive terms taken once).
[[gnu::always_inline]] inline double CircleHit(double cx, double cy, double radius_squared,
                                               double ox, double oy, double dx, double dy) {
  const double fx = ox - cx;
  const double fy = oy - cy;
  const double b = fx * dx + fy * dy;
  const double cc = fx * fx + fy * fy - radius_squared;
  const double disc = b * b - cc;
  if (disc < 0.0) return kInfinity;
  const double root = std::sqrt(disc);
  const double t = cc > 0.0 ? -b - root : -b + root;
  return t >= 0.0 ? t : kInfinity;
}

[[gnu::always_inline]] inline double SegmentHit(double sx, double sy, double ex, double ey,
                                                double ox, double oy, double dx, double dy) {
  const double denom = dx * ey - dy * ex;
  if (denom == 0.0) return kInfinity;
  const double ax = sx - ox;
  const double ay = sy - oy;
  const double t = (ax * ey - ay * ex) / denom;
  const double u = (ax * dy - ay * dx) / denom;
  return t >= 0.0 && u >= 0.0 && u <= 1.0 ? t : kInfinity;
}

// CircleHit and SegmentHit for two rays (one per lane) against one primitive: each lane does the
// scalar test's operations in its order, and a lane the scalar test would answer +inf early gets
// +inf from the masks (its quotient or root, computed anyway, is discarded).
[[gnu::always_inline]] inline Pair CircleHitPair(double cx, double cy, double radius_squared,
                                                 Pair ox, Pair oy, Pair dx, Pair dy) {
  const Pair fx = ox - cx;
  const Pair fy = oy - cy;
  const Pair b = fx * dx + fy * dy;
  const Pair cc = fx * fx + fy * fy - radius_squared;
  const Pair disc = b * b - cc;
  const Pair root = SqrtPair(disc);
  const Pair t = SelectPair(cc > 0.0, -b - root, -b + root);
  return SelectPair((disc >= 0.0) & (t >= 0.0), t, Splat(kInfinity));
}

[[gnu::always_inline]] inline Pair SegmentHitPair(double sx, double sy, double ex, double ey,
                                                  Pair ox, Pair oy, Pair dx, Pair dy) {
  const Pair denom = dx * ey - dy * ex;
  const Pair ax = sx - ox;
  const Pair ay = sy - oy;
  const Pair t = (ax * ey - ay * ex) / denom;
  const Pair u = (ax * dy - ay * dx) / denom;
  return SelectPair((denom != 0.0) & (t >= 0.0) & (u >= 0.0) & (u <= 1.0), t, Splat(kInfinity));
}

}  // namespace

inline double RayCaster::HitDistance(std::uint32_t item, double ox, double oy, double dx,
                                     double dy) const {
  if (item & kCircleBit) {
    const Circle& c = circles_[item & ~kCircleBit];
    return CircleHit(c.cx, c.cy, c.radius_squared, ox, oy, dx, dy);
  }
  const Segment& s = segments_[item];
  return SegmentHit(s.ax, s.ay, s.ex, s.ey, ox, oy, dx, dy);
}

inline double RayCaster::HitDistance(const SectorEntry& entry, double ox, double oy, double dx,
                                     double dy) {
  const std::array<double, 4>& g = entry.geometry;
  if (entry.item & kCircleBit) return CircleHit(g[0], g[1], g[2], ox, oy, dx, dy);
  return SegmentHit(g[0], g[1], g[2], g[3], ox, oy, dx, dy);
}

double RayCaster::Cast(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  return CastFromCell(origin, CellAt(origin), dir, max_range_m);
}

double RayCaster::CastUnlessInside(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  const int cell = CellAt(origin);  // off the grid there is nothing to be inside
  if (cell >= 0 && IsInsideSolidAt(origin, cell)) return 0.0;
  return CastFromCell(origin, cell, dir, max_range_m);
}

void RayCaster::CastPairUnlessInside(const std::array<Vec2, 2>& origins,
                                     const std::array<Vec2, 2>& dirs, double max_range_m,
                                     std::array<double, 2>& out) const {
  const int cell = CellAt(origins[0]);
  const int sector = SectorOf(dirs[0].x(), dirs[0].y());
  if (max_range_m <= beam_range_m_ && cell >= 0 && sector >= 0 && CellAt(origins[1]) == cell &&
      SectorOf(dirs[1].x(), dirs[1].y()) == sector && !IsInsideSolidAt(origins[0], cell) &&
      !IsInsideSolidAt(origins[1], cell)) {
    const SectorCell* lists = sector_cells_[cell].load(std::memory_order_acquire);
    if (lists == nullptr) lists = BuildSectorCell(cell);
    if ((lists->overflow >> sector & 1u) == 0) {
      const Pair ox{origins[0].x(), origins[1].x()};
      const Pair oy{origins[0].y(), origins[1].y()};
      const Pair dx{dirs[0].x(), dirs[1].x()};
      const Pair dy{dirs[0].y(), dirs[1].y()};
      Pair best = Splat(kInfinity);
      // The lanes still looking: CastFromCell's loop ends for a lane at the first candidate
      // whose reach it has met.
      PairMask open = {-1, -1};
      for (int k = lists->begin[sector], end = lists->begin[sector + 1]; k < end; ++k) {
        const SectorEntry& entry = lists->entries[k];
        open &= best > static_cast<double>(entry.reach);
        if (open[0] == 0 && open[1] == 0) break;
        const std::array<double, 4>& g = entry.geometry;
        const Pair hit = entry.item & kCircleBit
                             ? CircleHitPair(g[0], g[1], g[2], ox, oy, dx, dy)
                             : SegmentHitPair(g[0], g[1], g[2], g[3], ox, oy, dx, dy);
        best = SelectPair(open & (hit < best), hit, best);  // std::min(best, hit) in each lane
      }
      for (int lane = 0; lane < 2; ++lane) {
        out[lane] = best[lane] <= max_range_m ? best[lane] : kInfinity;
      }
      return;
    }
  }
  for (int lane = 0; lane < 2; ++lane) {
    out[lane] = CastUnlessInside(origins[lane], dirs[lane], max_range_m);
  }
}

double RayCaster::CastFromCell(const Vec2& origin, int cell, const Vec2& dir,
                               double max_range_m) const {
  if (max_range_m <= beam_range_m_) {
    const int sector = SectorOf(dir.x(), dir.y());
    if (cell >= 0 && sector >= 0) {
      const SectorCell* lists = sector_cells_[cell].load(std::memory_order_acquire);
      if (lists == nullptr) lists = BuildSectorCell(cell);
      if ((lists->overflow >> sector & 1u) == 0) {
        double best = kInfinity;
        for (int k = lists->begin[sector], end = lists->begin[sector + 1]; k < end; ++k) {
          const SectorEntry& entry = lists->entries[k];
          if (best <= entry.reach) break;  // this and every later candidate is no nearer
          best = std::min(best, HitDistance(entry, origin.x(), origin.y(), dir.x(), dir.y()));
        }
        return best <= max_range_m ? best : kInfinity;
      }
    }
  }
  return CastByTraversal(origin, dir, max_range_m);
}

double RayCaster::CastByTraversal(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  const double ox = origin.x();
  const double oy = origin.y();
  const double dx = dir.x();
  const double dy = dir.y();

  // Clip [0, max_range] to the grid's box (slab method).
  double t_enter = 0.0;
  double t_leave = max_range_m;
  const double lo[2] = {origin_x_, origin_y_};
  const double hi[2] = {origin_x_ + nx_ * cell_size_, origin_y_ + ny_ * cell_size_};
  const double o[2] = {ox, oy};
  const double d[2] = {dx, dy};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis]) return kInfinity;
      continue;
    }
    double t0 = (lo[axis] - o[axis]) / d[axis];
    double t1 = (hi[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_leave = std::min(t_leave, t1);
  }
  if (t_enter > t_leave) return kInfinity;

  // The traversal state: the current cell and the ray parameters of its next x and y borders.
  // A jump re-locates the ray (a few multiplications and conversions), which pays only when it
  // skips at least two cells.
  constexpr int kMinUsefulSkip = 3;
  const double inv_cell = 1.0 / cell_size_;
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? 1 : -1;
  const double t_delta_x = dx != 0.0 ? cell_size_ / std::abs(dx) : kInfinity;
  const double t_delta_y = dy != 0.0 ? cell_size_ / std::abs(dy) : kInfinity;
  int ix = 0;
  int iy = 0;
  double t_max_x = kInfinity;
  double t_max_y = kInfinity;
  const double inv_dx = 1.0 / dx;  // +-inf for an axis-parallel ray, never used then
  const double inv_dy = 1.0 / dy;
  const auto locate = [&](double t) {
    ix = std::clamp(static_cast<int>((ox + t * dx - origin_x_) * inv_cell), 0, nx_ - 1);
    iy = std::clamp(static_cast<int>((oy + t * dy - origin_y_) * inv_cell), 0, ny_ - 1);
    if (dx != 0.0) t_max_x = (origin_x_ + (ix + (dx > 0.0)) * cell_size_ - ox) * inv_dx;
    if (dy != 0.0) t_max_y = (origin_y_ + (iy + (dy > 0.0)) * cell_size_ - oy) * inv_dy;
  };
  locate(t_enter);
  double t_cell = t_enter;  // where the ray entered the current cell

  double best = kInfinity;
  for (;;) {
    const int cell = CellIndex(ix, iy);
    // Empty space: every cell within skip - 1 cells (Chebyshev) is empty too, so the ray can jump
    // (skip - 1) cell sizes without passing any primitive.
    if (const int skip = empty_skip_[cell]; skip >= kMinUsefulSkip) {
      t_cell += (skip - 1) * cell_size_;
      if (t_cell > t_leave) break;
      locate(t_cell);
      continue;
    }
    for (std::uint32_t k = cell_begin_[cell], end = cell_begin_[cell + 1]; k < end; ++k) {
      best = std::min(best, HitDistance(items_[k], ox, oy, dx, dy));
    }
    const double t_exit = std::min(t_max_x, t_max_y);
    if (best <= t_exit || t_exit > t_leave) break;
    t_cell = t_exit;
    // Step to the neighbour across the nearer border, without a branch: which border comes
    // first is a coin toss for most rays, and a mispredicted branch costs more than the step.
    const bool across_x = t_max_x < t_max_y;
    ix += across_x ? step_x : 0;
    iy += across_x ? 0 : step_y;
    t_max_x += across_x ? t_delta_x : 0.0;
    t_max_y += across_x ? 0.0 : t_delta_y;
    if (static_cast<unsigned>(ix) >= static_cast<unsigned>(nx_) ||
        static_cast<unsigned>(iy) >= static_cast<unsigned>(ny_)) {
      break;
    }
  }
  return best <= max_range_m ? best : kInfinity;
}

namespace {

// The distance from 'p' to the box [lo, hi] (0 inside).
double PointBoxDistance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

// Of vectors spanning an arc under pi, the most clockwise and the most counter-clockwise.
void ArcEnds(std::span<const Vec2> v, Vec2& first, Vec2& last) {
  first = last = v[0];
  for (const Vec2& x : v.subspan(1)) {
    if (Cross(first, x) < 0.0) first = x;
    if (Cross(last, x) > 0.0) last = x;
  }
}

}  // namespace

const RayCaster::SectorCell* RayCaster::BuildSectorCell(int cell) const {
  // The cell's box, grown so that an origin an ulp outside it (assigned to it by rounding) is in
  // it, as the traversal's buckets are.
  constexpr double kSlackM = 1e-6;
  // Nearer than this, a primitive may be met in any direction (the arc nears pi).
  constexpr double kNearM = 1e-3;
  // Each arc is widened by this much of a sector (far more than the rounding of its ends, of a
  // beam's direction and of the hit tests' acceptance, 1e-12 at most at 1 mm).
  constexpr double kWidenSectors = 1e-6;
  const int ix = cell % nx_;
  const int iy = cell / nx_;
  const Vec2 lo =
      Vec2(origin_x_ + ix * cell_size_, origin_y_ + iy * cell_size_) - Vec2::Constant(kSlackM);
  const Vec2 hi = lo + Vec2::Constant(cell_size_ + 2 * kSlackM);
  const Vec2 centre = 0.5 * (lo + hi);
  const double half_diagonal = 0.5 * (hi - lo).norm();
  const Vec2 corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  const double reach = beam_range_m_ + kSlackM;

  // The primitives near enough to matter: every one, in a world of few (a box test rejects the
  // far ones), else those of the grid cells within reach.
  std::vector<std::uint32_t> near;
  const std::size_t primitives = segments_.size() + circles_.size();
  if (primitives <= kFewPrimitives) {
    const auto box_gap_squared = [&](double x0, double y0, double x1, double y1) {
      const double gx = std::max({0.0, x0 - hi.x(), lo.x() - x1});
      const double gy = std::max({0.0, y0 - hi.y(), lo.y() - y1});
      return gx * gx + gy * gy;
    };
    const double reach_squared = reach * reach;
    for (std::uint32_t i = 0; i < segments_.size(); ++i) {
      const Segment& seg = segments_[i];
      const double x1 = seg.ax + seg.ex;
      const double y1 = seg.ay + seg.ey;
      if (box_gap_squared(std::min(seg.ax, x1), std::min(seg.ay, y1), std::max(seg.ax, x1),
                          std::max(seg.ay, y1)) <= reach_squared) {
        near.push_back(i);
      }
    }
    for (std::uint32_t i = 0; i < circles_.size(); ++i) {
      const Circle& c = circles_[i];
      const double r = std::sqrt(c.radius_squared);
      if (box_gap_squared(c.cx - r, c.cy - r, c.cx + r, c.cy + r) <= reach_squared) {
        near.push_back(i | kCircleBit);
      }
    }
  } else {
    ForEachItemNear(centre, half_diagonal + reach, [&](std::uint32_t item) {
      near.push_back(item);
      return false;
    });
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
  }

  // Each candidate's sectors [first, last] (mod kSectors) and its reach: its distance from the
  // box, rounded down to a float, less a margin for the hit tests' rounding (a hit's t may fall
  // short of the true distance by ~1e-16 of it).
  struct Spread {
    SectorEntry entry;
    int first, last;
  };
  std::vector<Spread> spreads;
  spreads.reserve(near.size());
  const auto add = [&](std::uint32_t item, double distance, int first, int last) {
    const double shortened = distance - kSlackM;
    float r = static_cast<float>(shortened);
    if (r > shortened) r = std::nextafter(r, -1.0f);
    std::array<double, 4> geometry;
    if (item & kCircleBit) {
      const Circle& c = circles_[item & ~kCircleBit];
      geometry = {c.cx, c.cy, c.radius_squared, 0.0};
    } else {
      const Segment& seg = segments_[item];
      geometry = {seg.ax, seg.ay, seg.ex, seg.ey};
    }
    spreads.push_back({{std::max(r, 0.0f), item, geometry}, first, last});
  };
  const auto all_sectors = [&](std::uint32_t item, double distance) {
    add(item, distance, 0, kSectors - 1);
  };
  // The sectors of the arc from 'first' counter-clockwise to 'last' (under pi), widened.
  const auto arc = [&](std::uint32_t item, double distance, const Vec2& first, const Vec2& last) {
    // The diamond angle in sectors, unclamped.
    const auto position = [](const Vec2& v) { return DiamondAngle(v.x(), v.y()) * (kSectors / 4); };
    const double from = position(first);
    double to = position(last);
    if (to < from) to += kSectors;
    add(item, distance, static_cast<int>(std::floor(from - kWidenSectors)),
        static_cast<int>(std::floor(to + kWidenSectors)));
  };
  for (const std::uint32_t item : near) {
    if (item & kCircleBit) {
      const Circle& c = circles_[item & ~kCircleBit];
      const Vec2 at(c.cx, c.cy);
      const double radius = std::sqrt(c.radius_squared);
      const double gap = PointBoxDistance(at, lo, hi) - radius;
      if (gap > reach) continue;
      // A box wholly outside the circle is 'gap' from it at least; from inside, a beam meets the
      // circle at its exit, anywhere from 0.
      const double distance = std::max(gap, 0.0);
      // The directions from the box to the disc lie within those to the disc grown by the
      // box's half diagonal, seen from its centre.
      const Vec2 to = at - centre;
      const double grown = radius + half_diagonal;
      const double apart = to.norm();
      if (apart <= grown + kNearM) {
        all_sectors(item, distance);
        continue;
      }
      const double half = std::asin(grown / apart);
      const double cos_half = std::cos(half);
      const double sin_half = std::sin(half);
      arc(item, distance,
          Vec2(cos_half * to.x() + sin_half * to.y(), -sin_half * to.x() + cos_half * to.y()),
          Vec2(cos_half * to.x() - sin_half * to.y(), sin_half * to.x() + cos_half * to.y()));
    } else {
      const Segment& seg = segments_[item];
      const Vec2 a(seg.ax, seg.ay);
      const Vec2 b(seg.ax + seg.ex, seg.ay + seg.ey);
      double distance = 0.0;
      if (!SegmentTouchesBox(a, b, lo, hi)) {
        distance = std::min(PointBoxDistance(a, lo, hi), PointBoxDistance(b, lo, hi));
        for (const Vec2& corner : corners) {
          distance = std::min(distance, std::sqrt(PointSegmentDistanceSquared(corner, a, b)));
        }
      }
      if (distance > reach) continue;
      if (distance <= kNearM) {
        all_sectors(item, distance);
        continue;
      }
      // The directions from the box to the segment: those of their Minkowski difference, the
      // convex hull of endpoint - corner, whose arc runs between two of those eight vectors.
      std::array<Vec2, 8> spokes;
      for (int k = 0; k < 4; ++k) {
        spokes[k] = a - corners[k];
        spokes[4 + k] = b - corners[k];
      }
      Vec2 first, last;
      ArcEnds(spokes, first, last);
      arc(item, distance, first, last);
    }
  }

  // Nearest first in every sector: sort once, then deal out in order.
  std::sort(spreads.begin(), spreads.end(), [](const Spread& a, const Spread& b) {
    return a.entry.reach < b.entry.reach ||
           (a.entry.reach == b.entry.reach && a.entry.item < b.entry.item);
  });
  const auto for_sectors = [](const Spread& spread, const auto& visit) {
    for (int s = spread.first; s <= spread.last; ++s) visit((s % kSectors + kSectors) % kSectors);
  };
  std::array<int, kSectors> count{};
  for (const Spread& spread : spreads) for_sectors(spread, [&](int s) { ++count[s]; });
  auto* built = new SectorCell;
  std::array<int, kSectors> fill{};
  int total = 0;
  for (int s = 0; s < kSectors; ++s) {
    built->begin[s] = static_cast<std::uint16_t>(total);
    fill[s] = total;
    if (count[s] > kMaxCandidates) {
      built->overflow |= 1u << s;
    } else {
      total += count[s];
    }
  }
  built->begin[kSectors] = static_cast<std::uint16_t>(total);
  built->entries.resize(total);
  for (const Spread& spread : spreads) {
    for_sectors(spread, [&](int s) {
      if ((built->overflow >> s & 1u) == 0) built->entries[fill[s]++] = spread.entry;
    });
  }
  // Another thread may have built the same lists meanwhile; the first published is kept.
  const SectorCell* expected = nullptr;
  if (sector_cells_[cell].compare_exchange_strong(expected, built, std::memory_order_acq_rel,
                                                  std::memory_order_acquire)) {
    return built;
  }
  delete built;
  return expected;
}

RayCaster::SectorStats RayCaster::sector_stats() const {
  SectorStats stats;
  if (sector_cells_ == nullptr) return stats;
  for (std::size_t c = 0, n = static_cast<std::size_t>(nx_) * ny_; c < n; ++c) {
    const SectorCell* lists = sector_cells_[c].load(std::memory_order_acquire);
    if (lists == nullptr) continue;
    ++stats.cells;
    stats.sectors += kSectors;
    stats.candidates += static_cast<std::int64_t>(lists->entries.size());
    stats.overflowing += std::popcount(lists->overflow);
  }
  return stats;
}

void RayCaster::CastFan(const Vec2& origin, double first_angle_rad, double increment_rad,
                        std::span<const Vec2> dirs, double max_range_m, std::span<double> out,
                        FanScratch& scratch) const {
  const int n = static_cast<int>(dirs.size());
  std::fill(out.begin(), out.begin() + n, kInfinity);
  if (n == 0) return;
  if (scratch.seen_segment.size() != segments_.size() ||
      scratch.seen_circle.size() != circles_.size() || ++scratch.query == 0) {
    scratch.seen_segment.assign(segments_.size(), 0);
    scratch.seen_circle.assign(circles_.size(), 0);
    scratch.query = 1;
  }
  const std::uint32_t query = scratch.query;
  const double ox = origin.x();
  const double oy = origin.y();
  const double two_pi = 2.0 * M_PI;

  // Calls test(k) for every beam k whose angle may lie in [start, start + width] (width <= pi),
  // with one beam of slack each side: the exact intersection decides.
  const auto for_beams_in = [&](double start, double width, const auto& test) {
    double s = std::fmod(start - first_angle_rad, two_pi);
    if (s < 0.0) s += two_pi;
    for (const double offset : {0.0, -two_pi}) {
      const int lo = std::max(0, static_cast<int>(std::ceil((s + offset) / increment_rad)) - 1);
      const int hi =
          std::min(n - 1, static_cast<int>(std::floor((s + offset + width) / increment_rad)) + 1);
      for (int k = lo; k <= hi; ++k) test(k);
    }
  };
  const auto all_beams = [&](const auto& test) {
    for (int k = 0; k < n; ++k) test(k);
  };

  const double max_range_squared = max_range_m * max_range_m;
  ForEachItemNear(origin, max_range_m, [&](std::uint32_t item) {
    if (item & kCircleBit) {
      const std::uint32_t index = item & ~kCircleBit;
      if (scratch.seen_circle[index] == query) return false;
      scratch.seen_circle[index] = query;
      const Circle& c = circles_[index];
      const double fx = ox - c.cx;
      const double fy = oy - c.cy;
      const double distance_squared = fx * fx + fy * fy;
      const double radius = std::sqrt(c.radius_squared);
      if (std::sqrt(distance_squared) - radius > max_range_m) return false;
      // The same arithmetic as Cast, so both give identical ranges.
      const auto test = [&](int beam) {
        const double dx = dirs[beam].x();
        const double dy = dirs[beam].y();
        const double b = fx * dx + fy * dy;
        const double cc = distance_squared - c.radius_squared;
        const double disc = b * b - cc;
        if (disc < 0.0) return;
        const double root = std::sqrt(disc);
        const double t = cc > 0.0 ? -b - root : -b + root;
        if (t >= 0.0 && t < out[beam]) out[beam] = t;
      };
      if (distance_squared <= c.radius_squared) {
        all_beams(test);  // inside or on the circle: every beam meets it
      } else {
        const double half = std::asin(radius / std::sqrt(distance_squared));
        for_beams_in(std::atan2(-fy, -fx) - half, 2.0 * half, test);
      }
    } else {
      if (scratch.seen_segment[item] == query) return false;
      scratch.seen_segment[item] = query;
      const Segment& s = segments_[item];
      const Vec2 a(s.ax, s.ay);
      const Vec2 b(s.ax + s.ex, s.ay + s.ey);
      if (PointSegmentDistanceSquared(origin, a, b) > max_range_squared) return false;
      const double ax = s.ax - ox;
      const double ay = s.ay - oy;
      const auto test = [&](int beam) {
        const double dx = dirs[beam].x();
        const double dy = dirs[beam].y();
        const double denom = dx * s.ey - dy * s.ex;
        if (denom == 0.0) return;
        const double t = (ax * s.ey - ay * s.ex) / denom;
        const double u = (ax * dy - ay * dx) / denom;
        if (t >= 0.0 && u >= 0.0 && u <= 1.0 && t < out[beam]) out[beam] = t;
      };
      // The segment subtends the angle from its first endpoint (seen counter-clockwise) to
      // the other, under pi. Seen edge-on from a point of its line, only a ray along the line
      // could meet it (no hit, as in Cast), unless the origin lies on it (every beam: t = 0).
      const Vec2 pa(ax, ay);
      const Vec2 pb = b - origin;
      const double cross = Cross(pa, pb);
      if (cross == 0.0) {
        if (pa.dot(pb) <= 0.0) all_beams(test);
        return false;
      }
      const Vec2& first = cross > 0.0 ? pa : pb;
      for_beams_in(std::atan2(first.y(), first.x()), std::atan2(std::abs(cross), pa.dot(pb)), test);
    }
    return false;
  });
  for (int k = 0; k < n; ++k) {
    if (out[k] > max_range_m) out[k] = kInfinity;
  }
}

bool RayCaster::IsInsideSolid(const Vec2& point) const {
  const int cell = CellAt(point);  // off the grid there is nothing
  return cell >= 0 && IsInsideSolidAt(point, cell);
}

bool RayCaster::IsInsideSolidByTest(const Vec2& point) const {
  const int cell = CellAt(point);
  return cell >= 0 && IsInsideSolidInCell(point, cell);
}

bool RayCaster::IsInsideSolidInCell(const Vec2& point, int cell) const {
  for (std::uint32_t k = solid_begin_[cell], end = solid_begin_[cell + 1]; k < end; ++k) {
    const std::uint32_t item = solids_[k];
    if (item & kCircleBit) {
      const Circle& c = circles_[item & ~kCircleBit];
      const double ddx = point.x() - c.cx;
      const double ddy = point.y() - c.cy;
      if (ddx * ddx + ddy * ddy < c.radius_squared) return true;
    } else if (PointInPolygon(point, polygons_[item])) {
      return true;
    }
  }
  return false;
}

bool RayCaster::AnySolidNear(const Vec2& center, double radius_m) const {
  const double radius_squared = radius_m * radius_m;
  const bool near = ForEachItemNear(center, radius_m, [&](std::uint32_t item) {
    if (item & kCircleBit) {
      const Circle& c = circles_[item & ~kCircleBit];
      const double reach = radius_m + std::sqrt(c.radius_squared);
      return (center - Vec2(c.cx, c.cy)).squaredNorm() <= reach * reach;
    }
    const Segment& seg = segments_[item];
    const Vec2 a(seg.ax, seg.ay);
    return PointSegmentDistanceSquared(center, a, a + Vec2(seg.ex, seg.ey)) <= radius_squared;
  });
  // Off the grid there is nothing; a robot inside a solid is near it too.
  return near || IsInsideSolid(center);
}

double CastBruteForce(const WorldGeometry& geometry, const Vec2& origin, const Vec2& dir,
                      double max_range_m) {
  double best = kInfinity;
  for (const Polygon& polygon : geometry.polygons) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      best = std::min(
          best, RaySegmentDistance(origin, dir, polygon[i], polygon[(i + 1) % polygon.size()]));
    }
  }
  for (const Disc& disc : geometry.discs) {
    best = std::min(best, RayCircleDistance(origin, dir, disc.center, disc.radius_m));
  }
  return best <= max_range_m ? best : kInfinity;
}

}  // namespace odolab::sim

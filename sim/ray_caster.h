// RayCaster: fast exact ray casts against a world's static solids, for the LiDAR.
//
// The solids' boundary segments and circles are bucketed into a uniform grid, and a ray visits
// the grid cells it crosses in order (Amanatides & Woo, "A Fast Voxel Traversal Algorithm for
// Ray Tracing", Eurographics 1987), testing only the primitives of each cell and stopping at the
// first cell that contains a hit nearer than its far side. Across empty space it jumps ahead by
// the cell's distance to the nearest non-empty cell (precomputed; the idea of ray marching on a
// distance transform, as in range_libc). Intersections are exact (no discretisation);
// CastBruteForce is the plain reference it is tested against.
//
// A beam cast on its own (the simulator's LiDAR fires each beam from the pose the robot has when
// it fires) is answered without the traversal where it can be: per grid cell and per direction
// sector, the primitives that any ray from that cell with a direction in that sector could meet
// within the beam range (the directions from the cell's box to a primitive are those of their
// Minkowski difference, an arc under pi). A cast tests only those, with the traversal's own
// arithmetic, so it returns the same bits; a cell's lists are built the first time a beam starts
// there (an outdoor world is never indexed where no robot drove), and a sector with more than a
// few candidates falls back to the traversal.
//
// Box2D (b2World::RayCast) is kept for what moves; this structure holds only the static world.
#ifndef ODOLAB_SIM_RAY_CASTER_H_
#define ODOLAB_SIM_RAY_CASTER_H_

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "sim/geometry.h"
#include "sim/world_geometry.h"

namespace odolab::sim {

class RayCaster {
 public:
  // 0.25 m cells hold a few primitives each in the shipped worlds and a 3.5 m beam crosses at most
  // ~30 of them; much smaller cells cost more steps, much larger ones more intersection tests.
  static constexpr double kDefaultCellSizeM = 0.25;

  // Casts of at most 'beam_range_m' (the LiDAR's range_max; 0: none) are answered from the
  // per-cell sector lists described above.
  explicit RayCaster(const WorldGeometry& geometry, double cell_size_m = kDefaultCellSizeM,
                     double beam_range_m = 0.0);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Returns the distance in metres from 'origin' along the unit vector 'dir' to the first solid
  // boundary, or +inf if there is none within 'max_range_m'. From inside a solid this is the
  // distance to a boundary of it; callers check IsInsideSolid first. Safe to call from any
  // number of threads (a cell's sector lists are published atomically, once).
  double Cast(const Vec2& origin, const Vec2& dir, double max_range_m) const;
  // The same by the cell traversal alone (the reference the sector lists are held to).
  double CastByTraversal(const Vec2& origin, const Vec2& dir, double max_range_m) const;
  // Returns 0 if 'origin' lies inside a solid (IsInsideSolid), else Cast(origin, dir,
  // max_range_m): a LiDAR beam's two questions, answered from one look-up of the origin's cell.
  double CastUnlessInside(const Vec2& origin, const Vec2& dir, double max_range_m) const;
  // Two such beams at once: out[i] = CastUnlessInside(origins[i], dirs[i], max_range_m), bit for
  // bit. Where both start in one cell and point into one sector (a LiDAR's successive beams
  // almost always do), the sector's candidates are tested against both in the two lanes of one
  // register (sim/lane_pair.h), half the divisions and square roots; else each is cast alone.
  void CastPairUnlessInside(const std::array<Vec2, 2>& origins, const std::array<Vec2, 2>& dirs,
                            double max_range_m, std::array<double, 2>& out) const;

  // The sectors of the direction circle, and the most candidates a sector's list holds.
  static constexpr int kSectors = 32;
  static constexpr int kMaxCandidates = 24;
  // Up to this many primitives, a cell's lists are built from all of them (a box test each)
  // rather than from the grid cells within reach.
  static constexpr std::size_t kFewPrimitives = 1024;
  // Returns the sector of direction (x, y) (not zero): kSectors equal steps of the "diamond
  // angle", a monotone stand-in for atan2 that costs one division; -1 for NaN.
  static int SectorOf(double x, double y) {
    const double p = DiamondAngle(x, y);
    if (!(p >= 0.0)) return -1;
    return std::min(kSectors - 1, static_cast<int>(p * (kSectors / 4)));
  }
  // The "diamond angle" of (x, y) (not zero), in [0, 4): a quarter turn per unit,
  // counter-clockwise from +x, monotone in the angle, for one division instead of atan2's cost.
  static double DiamondAngle(double x, double y) {
    if (y >= 0.0) return x >= 0.0 ? y / (x + y) : 1.0 - x / (y - x);
    return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
  }
  // For tests and benchmarks: how the cells built so far split, over their sectors, into
  // candidates tested and sectors left to the traversal.
  struct SectorStats {
    std::int64_t cells = 0, sectors = 0, candidates = 0, overflowing = 0;
  };
  SectorStats sector_stats() const;

  // Which primitives one CastFan call has already looked at; reuse one per thread.
  struct FanScratch {
    std::vector<std::uint32_t> seen_segment;
    std::vector<std::uint32_t> seen_circle;
    std::uint32_t query = 0;
  };

  // Casts a fan of rays from one origin, as a LiDAR revolution does: out[k] receives what
  // Cast(origin, dirs[k], max_range_m) returns. dirs[k] must point at first_angle_rad +
  // k * increment_rad (increment_rad > 0; within rounding). Instead of walking cells per ray, it
  // visits each primitive within range once and tests it only against the beams inside the
  // angle it subtends.
  void CastFan(const Vec2& origin, double first_angle_rad, double increment_rad,
               std::span<const Vec2> dirs, double max_range_m, std::span<double> out,
               FanScratch& scratch) const;

  // Returns true if 'point' lies inside any solid.
  bool IsInsideSolid(const Vec2& point) const;
  // The same by testing the solids of its cell (the reference: IsInsideSolid answers a cell that
  // no boundary touches from its region's one test).
  bool IsInsideSolidByTest(const Vec2& point) const;

  // Returns true if a solid's boundary comes within 'radius_m' of 'center', or 'center' lies
  // inside a solid.
  bool AnySolidNear(const Vec2& center, double radius_m) const;

  std::size_t segment_count() const { return segments_.size(); }
  std::size_t circle_count() const { return circles_.size(); }

 private:
  struct Segment {
    double ax, ay;  // start
    double ex, ey;  // end - start
  };
  struct Circle {
    double cx, cy, radius_squared;
  };
  // A grid item is a segment index, or a circle index with kCircleBit set.
  static constexpr std::uint32_t kCircleBit = 0x80000000u;

  int CellIndex(int ix, int iy) const { return iy * nx_ + ix; }
  // The index of the cell holding 'point', or -1 off the grid (or for NaN).
  int CellAt(const Vec2& point) const {
    const double fx = (point.x() - origin_x_) * inv_cell_size_;
    const double fy = (point.y() - origin_y_) * inv_cell_size_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return -1;
    return CellIndex(static_cast<int>(fx), static_cast<int>(fy));
  }
  // The cells [x0, x1] x [y0, y1] that 'box' overlaps, grown by one cell each way against
  // rounding and clamped to the grid.
  void CellRange(const Aabb& box, int& x0, int& y0, int& x1, int& y1) const;
  // Calls visit(item) for every grid item of the cells within 'radius_m' (Chebyshev) of
  // 'center' (an item in several cells is visited once per cell); stops when visit returns true.
  // Returns whether it stopped.
  template <typename Visit>
  bool ForEachItemNear(const Vec2& center, double radius_m, const Visit& visit) const {
    Aabb box;
    box.Extend(center - Vec2::Constant(radius_m));
    box.Extend(center + Vec2::Constant(radius_m));
    int x0, y0, x1, y1;
    CellRange(box, x0, y0, x1, y1);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        const int cell = CellIndex(ix, iy);
        for (std::uint32_t k = cell_begin_[cell], end = cell_begin_[cell + 1]; k < end; ++k) {
          if (visit(items_[k])) return true;
        }
      }
    }
    return false;
  }

  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
  std::vector<Polygon> polygons_;  // for IsInsideSolid
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  double cell_size_ = kDefaultCellSizeM;
  double inv_cell_size_ = 1.0 / kDefaultCellSizeM;
  int nx_ = 1;
  int ny_ = 1;
  // Compressed rows: the items of cell c are items_[cell_begin_[c] .. cell_begin_[c + 1]).
  std::vector<std::uint32_t> cell_begin_;
  std::vector<std::uint32_t> items_;
  // The same layout for the solids (polygon index, or circle index with kCircleBit) whose bounding
  // box overlaps each cell.
  std::vector<std::uint32_t> solid_begin_;
  std::vector<std::uint32_t> solids_;
  // Per cell, the Chebyshev distance in cells to the nearest cell with a primitive (0 if it has
  // one), capped at kMaxSkip: the traversal jumps over empty space with it.
  static constexpr std::uint8_t kMaxSkip = 255;
  std::vector<std::uint8_t> empty_skip_;
  // Per cell: whether no boundary touches it and it lies outside every solid, or inside one, or
  // neither (a boundary touches it: test the point).
  static constexpr std::uint8_t kSideMixed = 0, kSideClear = 1, kSideSolid = 2;
  std::vector<std::uint8_t> cell_side_;
  bool IsInsideSolidInCell(const Vec2& point, int cell) const;
  // IsInsideSolid, given CellAt(point) >= 0.
  bool IsInsideSolidAt(const Vec2& point, int cell) const {
    if (cell_side_[cell] != kSideMixed) return cell_side_[cell] == kSideSolid;
    return IsInsideSolidInCell(point, cell);
  }
  // Cast, given cell = CellAt(origin).
  double CastFromCell(const Vec2& origin, int cell, const Vec2& dir, double max_range_m) const;

  // One cell's candidates: sector s's are entries[begin[s] .. begin[s + 1]), nearest first,
  // unless bit s of 'overflow' says the traversal answers that sector. 'reach' is at most the
  // distance from any point of the cell to the item, so a cast that has met something no
  // farther than an entry's reach can stop there.
  struct SectorEntry {
    float reach;
    std::uint32_t item;
    // The primitive itself, copied in so a cast reads its candidates in one stream: a segment's
    // ax, ay, ex, ey, or a circle's cx, cy, radius_squared (and 0).
    std::array<double, 4> geometry;
  };
  struct SectorCell {
    std::uint32_t overflow = 0;
    std::array<std::uint16_t, kSectors + 1> begin{};
    std::vector<SectorEntry> entries;
  };
  static_assert(kSectors <= 32 && kSectors % 4 == 0);
  // Returns the distance along the ray at which grid item 'item' is met (t >= 0), else +inf.
  double HitDistance(std::uint32_t item, double ox, double oy, double dx, double dy) const;
  // The same for a sector entry, from its copy of the primitive.
  static double HitDistance(const SectorEntry& entry, double ox, double oy, double dx, double dy);
  const SectorCell* BuildSectorCell(int cell) const;
  double beam_range_m_ = 0.0;
  // Per grid cell, its lists once built (null before).
  std::unique_ptr<std::atomic<const SectorCell*>[]> sector_cells_;
};

// Returns what RayCaster::Cast returns, by testing every boundary segment and circle.
double CastBruteForce(const WorldGeometry& geometry, const Vec2& origin, const Vec2& dir,
                      double max_range_m);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_RAY_CASTER_H_

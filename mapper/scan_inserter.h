// ScanInserter: log-odds updates of an OccupancyGrid from one LaserScan placed at a sensor pose.
//
// Per beam, with r its range, classed by base::IsReturn: a return (range_min <= r <= range_max)
// is a hit: the cells from the sensor to the end point get the miss update, the last
// 'obstacle_cells' of them the hit update; r > range_max or +inf is a no-return, which (with
// clear_no_return) clears the cells up to range_max; NaN, 0.0 (the real LDS-01 driver's "no
// reading") and r < range_min are skipped. The ray starts at the sensor (base_scan), not at
// base_link.
//
// Two presets:
//   Default()  OctoMap's semantics: hit 0.7 (+0.847), miss 0.4 (-0.405), clamped to
//              [0.12, 0.97]; exact ray traversal; the end cell is the obstacle; each cell is
//              updated at most once per scan, occupied winning over free; no-returns clear.
//   Lab()      the ROB521 Lab III mapper: ALPHA = 1, BETA = 1 (log-odds +1 / -1, unclamped),
//              Bresenham lines with both ends (skimage.draw.line), the last NUM_PTS_OBSTACLE = 3
//              cells of each beam occupied, every beam applied on its own, no-returns skipped.
//
// Where the obstacle cells sit (ROB521 solutions differ; the handout says "pixels at the end of
// a lidar beam"): kBeforeHit, the last 'obstacle_cells' cells of the walk to the end point (the
// end cell and the ones in front of it), or kPastHit, the end cell and the ones behind it: the
// beam is lengthened by obstacle_cells - 1 cells along its major axis and the last
// 'obstacle_cells' of the longer walk are the obstacle. With one obstacle cell both are the end
// cell alone.
#ifndef ODOLAB_MAPPER_SCAN_INSERTER_H_
#define ODOLAB_MAPPER_SCAN_INSERTER_H_

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/occupancy_grid.h"
#include "mapper/ray_trace.h"
#include "mapper/scan_kernels.h"
#include "mapper/zero_pages.h"

namespace odolab::mapper {

enum class RayWalk { kExact, kBresenham };
enum class ObstacleSide { kBeforeHit, kPastHit };

struct ScanInserterOptions {
  float hit_log_odds = 0.8472979f;    // l(0.7)
  float miss_log_odds = -0.4054651f;  // l(0.4)
  float min_log_odds = -1.9924302f;   // l(0.12)
  float max_log_odds = 3.4760986f;    // l(0.97)
  int obstacle_cells = 1;             // cells at the end of a hit beam marked occupied
  bool once_per_scan = true;          // each cell updated at most once per scan, occupied first
  bool clear_no_return = true;        // no-return beams clear free space up to range_max
  RayWalk ray_walk = RayWalk::kExact;
  ObstacleSide obstacle_side = ObstacleSide::kBeforeHit;  // where the obstacle cells go

  static ScanInserterOptions Default();
  static ScanInserterOptions Lab();
  // "default" or "lab"; throws std::invalid_argument otherwise.
  static ScanInserterOptions Preset(const std::string& name);
};

class ScanInserter {
 public:
  explicit ScanInserter(const ScanInserterOptions& options);

  // Inserts 'scan' taken from 'sensor' (the base_scan pose in the map frame when beam 0 fired).
  // With 'sensor_end' (the pose when the last beam fired) each beam is placed at the pose
  // interpolated at its own time: de-skewing a scan taken on the move.
  void Insert(const base::LaserScan& scan, const base::Pose2& sensor, OccupancyGrid& grid,
              const base::Pose2* sensor_end = nullptr);

  // The same updates by the plain route (each beam's cells collected by TraceRay or
  // BresenhamLine, then OccupancyGrid::Update): the reference Insert is tested against.
  void InsertReference(const base::LaserScan& scan, const base::Pose2& sensor, OccupancyGrid& grid,
                       const base::Pose2* sensor_end = nullptr);

  const ScanInserterOptions& options() const { return options_; }
  // Cell updates made so far (hits and misses).
  std::int64_t cell_updates() const { return cell_updates_; }
  // The bytes of its per-cell stamps' pages in memory (allocated on first touch, as the grid's).
  std::size_t ResidentBytes() const { return stamp_.ResidentBytes(); }
  // Cells the walks visited so far, updated or not (with once_per_scan, a cell another beam of
  // the scan already updated is visited but not updated again).
  std::int64_t cell_visits() const { return cell_visits_; }
  // Scans inserted in two passes through a byte map (see InsertByMarks), of all inserted by
  // Insert: the exact walk once per scan, every beam inside the grid.
  std::int64_t scans_by_marks() const { return scans_by_marks_; }

 private:
  // A beam in grid units, from the sensor to its end point.
  struct Beam {
    double x0, y0, x1, y1;
    int ix0, iy0, ix1, iy1;  // the cells of the two ends: floor of the above
    bool hit;
  };
  // The cells of 'beam''s walk: |dx| + |dy| + 1 for the exact walk, max(|dx|, |dy|) + 1 for
  // Bresenham.
  int CellCount(const Beam& beam) const {
    const int dx = std::abs(beam.ix1 - beam.ix0);
    const int dy = std::abs(beam.iy1 - beam.iy0);
    return options_.ray_walk == RayWalk::kExact ? dx + dy + 1 : std::max(dx, dy) + 1;
  }
  // Fills beams_ with the scan's usable beams; starts a new scan's stamps.
  void PrepareScan(const base::LaserScan& scan, const base::Pose2& sensor,
                   const OccupancyGrid& grid, const base::Pose2* sensor_end);
  // The cells of one beam, from the sensor's cell to the end's, into cells_.
  void Walk(const Beam& beam);
  // Walks the first 'count' cells of 'beam' from the sensor: the first 'free_count' get the miss
  // update (none with 'hits_only'), the others the hit update; with kDedupe, cells already
  // updated in this scan are left.
  template <bool kDedupe>
  void UpdateCells(const Beam& beam, int count, int free_count, bool hits_only,
                   OccupancyGrid& grid);

  // Whether both ends of 'beam' (so all its cells) lie inside 'grid'.
  static bool Inside(const Beam& beam, const OccupancyGrid& grid) {
    return std::min(beam.ix0, beam.ix1) >= 0 && std::min(beam.iy0, beam.iy1) >= 0 &&
           std::max(beam.ix0, beam.ix1) < grid.width() &&
           std::max(beam.iy0, beam.iy1) < grid.height();
  }
  // The once-per-scan miss updates of the first 'count_a' cells of exact walk 'a' and
  // 'count_b' of 'b', both inside the grid, the two walks interleaved.
  void MissTwoExactWalks(const Beam& a, int count_a, const Beam& b, int count_b,
                         OccupancyGrid& grid);

  // The once-per-scan updates of an exact-walk scan whose beams all lie inside the grid, in two
  // passes: the walks mark their cells in a byte map of the scan's bounding box (a plain store,
  // the same whichever beam comes first: 1 free, then 2 for the obstacle cells, which win), then
  // each marked cell is updated once, in raster order. Returns false, having done nothing, where
  // that does not apply or would not pay (a box much larger than the cells walked).
  bool InsertByMarks(OccupancyGrid& grid);

  ScanInserterOptions options_;
  std::vector<Beam> beams_;
  std::vector<std::uint8_t> marks_;  // InsertByMarks' byte map, all zero between scans
  // InsertByMarks' free walks: each beam's free cells and its walk's place longest first, then
  // by place where each walk starts, its state, its cells.
  std::vector<int> free_counts_, places_, by_count_;
  std::vector<scan_kernels::WalkStart> starts_;
  std::vector<scan_kernels::ExactWalk> walks_;
  std::vector<int> walk_counts_;
  // Beam directions in the sensor frame, for the last angle_min / increment / count seen.
  std::vector<double> local_cos_, local_sin_;
  // PrepareScan's scratch: the usable beams' directions, lengths and kinds, then their ends.
  std::vector<double> place_cos_, place_sin_, place_length_, place_x_, place_y_;
  std::vector<int> place_ix_, place_iy_;
  std::vector<std::uint8_t> place_hit_;
  double cached_angle_min_ = 0.0, cached_increment_ = 0.0;
  std::vector<Cell> cells_;
  ZeroPages<std::uint32_t> stamp_;  // per cell: the scan that last updated it (0: none)
  std::uint32_t scan_id_ = 0;
  std::int64_t cell_updates_ = 0;
  std::int64_t cell_visits_ = 0;
  std::int64_t scans_by_marks_ = 0;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_SCAN_INSERTER_H_

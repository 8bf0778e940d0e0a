// The scan inserter's inner loops' parts (mapper/scan_inserter.cc), in a header of their own so
// that the mapper benchmark can time each against the whole (README "Benchmarks": the walk's
// dependency chain and the cell updates' throughput, the two limits of the `default` preset).
// Not an interface: only the inserter (whose scratch holds walk states) and its benchmark use it.
#ifndef ODOLAB_MAPPER_SCAN_KERNELS_H_
#define ODOLAB_MAPPER_SCAN_KERNELS_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "mapper/occupancy_grid.h"

#if !defined(ODOLAB_PORTABLE) && defined(__SSE2__)
#include <emmintrin.h>
#endif
#if !defined(ODOLAB_PORTABLE) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace odolab::mapper::scan_kernels {

// The walks' arithmetic comes in two builds that give the same maps bit for bit (a test holds
// them to the reference; README "Portability"): SSE2 registers on x86-64, where the compiler
// otherwise turns the coin-toss selects below into branches, and plain C++ everywhere else (ARM,
// a Raspberry Pi) or with -DODOLAB_PORTABLE=ON. Each portable function spells out the SSE
// instruction's exact semantics (operand order of max/min, +0.0 from a cleared mask).
#if defined(ODOLAB_PORTABLE) || !defined(__SSE2__)
#define ODOLAB_SCAN_INSERTER_SSE2 0
#else
#define ODOLAB_SCAN_INSERTER_SSE2 1
#endif

// On x86-64 the marking walks also come in AVX2 (eight walks at a time), compiled for that
// instruction set alone and chosen at run time where the CPU has it: the same IEEE operations lane
// by lane, so the same marks (a test holds the two to each other on random walks).
#if ODOLAB_SCAN_INSERTER_SSE2 && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ODOLAB_SCAN_INSERTER_AVX2 1
#else
#define ODOLAB_SCAN_INSERTER_AVX2 0
#endif

#if ODOLAB_SCAN_INSERTER_SSE2
using Lane = __m128;  // a float in lane 0
inline Lane SetLane(float v) { return _mm_set_ss(v); }

// OccupancyGrid::Update's arithmetic in SSE registers: Known(clamp(old + delta)), an unobserved
// cell's +0.0 adding as 0, as maxss + minss in std::min(std::max(l, lo), hi)'s operand order,
// and a zero result stored as -0.0 (the sign bit or'ed in where the result equals zero).
inline void AddClamped(float* cell, Lane delta, Lane lo, Lane hi) {
  const __m128 old = _mm_load_ss(cell);
  const __m128 sum = _mm_min_ss(_mm_max_ss(_mm_add_ss(old, delta), lo), hi);
  const __m128 zero = _mm_cmpeq_ss(sum, _mm_setzero_ps());
  _mm_store_ss(cell, _mm_or_ps(sum, _mm_and_ps(zero, _mm_set_ss(-0.0f))));
}

// 'delta' if 'keep', else +0.0 (a mask, no branch).
inline Lane KeepIf(bool keep, Lane delta) {
  return _mm_and_ps(delta, _mm_castsi128_ps(_mm_cvtsi32_si128(-static_cast<int>(keep))));
}
#else
struct Lane {
  float v;
};
inline Lane SetLane(float v) { return {v}; }

// The same as the SSE build: maxss(a, b) is a > b ? a : b, minss(a, b) is a < b ? a : b.
inline void AddClamped(float* cell, Lane delta, Lane lo, Lane hi) {
  const float sum = *cell + delta.v;
  const float raised = sum > lo.v ? sum : lo.v;
  const float clamped = raised < hi.v ? raised : hi.v;
  *cell = clamped == 0.0f ? -0.0f : clamped;
}

inline Lane KeepIf(bool keep, Lane delta) { return {keep ? delta.v : 0.0f}; }
#endif

// The once-per-scan update of cell 'index': 'delta' if no beam of scan 'id' has updated it yet
// (its stamp says), else nothing; stamps it. Returns whether it was fresh.
inline bool AddOncePerScan(float* log_odds, std::uint32_t* stamp, std::uint32_t id, int index,
                           Lane delta, Lane lo, Lane hi) {
  const bool fresh = stamp[index] != id;
  stamp[index] = id;
  AddClamped(log_odds + index, KeepIf(fresh, delta), lo, hi);
  return fresh;
}

// The exact walk on flat indices (TraceRay's arithmetic, so the same cells), as a state that
// steps on request: a step across x adds +-1 to the index, one across y +-'w'. The next border
// crossed is x if t_max_x < t_max_y; as both outcomes are coin tosses the choice is a mask, not a
// branch (adding 0.0 to a positive t_max leaves it unchanged, as the reference's 'if' does). On
// a byte map 'w' is its row; on a grid's tiles, whose index is no line of the coordinates, the
// walk runs on the coordinates packed as (iy << 32) + ix (w = kCoordinates; UnpackedIndex).
struct ExactWalk {
  std::int64_t index;
#if ODOLAB_SCAN_INSERTER_SSE2
  __m128d t_max, t_delta;  // lane 0: x, lane 1: y
#else
  double t_max_x, t_max_y, t_delta_x, t_delta_y;
#endif
  std::int64_t step_x, step_y;

  ExactWalk() = default;
  ExactWalk(double x0, double y0, double x1, double y1, int ix0, int iy0, std::int64_t w) {
    const double dx = x1 - x0;
    const double dy = y1 - y0;
    step_x = dx > 0 ? 1 : -1;
    step_y = dy > 0 ? w : -w;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
    const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
    const double max_x = dx != 0.0 ? ((dx > 0 ? ix0 + 1 : ix0) - x0) / dx : kInf;
    const double max_y = dy != 0.0 ? ((dy > 0 ? iy0 + 1 : iy0) - y0) / dy : kInf;
#if ODOLAB_SCAN_INSERTER_SSE2
    t_delta = _mm_set_pd(delta_y, delta_x);
    t_max = _mm_set_pd(max_y, max_x);
#else
    t_delta_x = delta_x;
    t_delta_y = delta_y;
    t_max_x = max_x;
    t_max_y = max_y;
#endif
    index = iy0 * w + ix0;
  }
  void Step() {
#if ODOLAB_SCAN_INSERTER_SSE2
    const __m128d across_x = _mm_cmplt_sd(t_max, _mm_unpackhi_pd(t_max, t_max));
    const __m128d choose =
        _mm_xor_pd(_mm_unpacklo_pd(across_x, across_x), _mm_castsi128_pd(_mm_set_epi64x(-1, 0)));
    t_max = _mm_add_pd(t_max, _mm_and_pd(choose, t_delta));
    const std::int64_t x_mask = -static_cast<std::int64_t>(_mm_movemask_pd(across_x) & 1);
#else
    const bool across = t_max_x < t_max_y;
    // Both lanes add, one of them +0.0, as the masked SSE add does.
    t_max_x += across ? t_delta_x : 0.0;
    t_max_y += across ? 0.0 : t_delta_y;
    const std::int64_t x_mask = -static_cast<std::int64_t>(across);
#endif
    index += (step_x & x_mask) | (step_y & ~x_mask);
  }
};

// The row stride that packs a walk's coordinates (ix, iy >= 0) into its index, and the grid
// index of the packed coordinates.
inline constexpr std::int64_t kCoordinates = std::int64_t{1} << 32;
inline int UnpackedIndex(const OccupancyGrid& grid, std::int64_t packed) {
  return grid.Index(static_cast<int>(packed & 0xFFFFFFFF), static_cast<int>(packed >> 32));
}

// std::floor to int without a libm call (x86-64 has no floor instruction before SSE4.1); the
// same value for every v within the int range, which grid coordinates are.
inline int FloorToInt(double v) {
  const int i = static_cast<int>(v);  // truncates towards zero
  return i - (v < i);
}

// The places of walks in longest-first order, by a counting sort on their cell counts (stable:
// equal counts keep their order): place[i] for each counts[i] > 0, -1 for the others. Returns
// how many were placed; 'buckets' is scratch. Walks of equal length then run side by side and
// end together, so MarkExactWalks refills its lanes in fewer rounds.
inline int LongestFirst(const int* counts, int n, std::vector<int>& buckets, int* place) {
  int longest = 0;
  for (int i = 0; i < n; ++i) longest = std::max(longest, counts[i]);
  buckets.assign(static_cast<std::size_t>(longest) + 2, 0);
  for (int i = 0; i < n; ++i) {
    if (counts[i] > 0) ++buckets[longest - counts[i] + 1];
  }
  for (int c = 1; c <= longest + 1; ++c) buckets[c] += buckets[c - 1];
  for (int i = 0; i < n; ++i) place[i] = counts[i] > 0 ? buckets[longest - counts[i]]++ : -1;
  return buckets[longest + 1];
}

// Where an exact walk starts: its beam in grid units, its first cell, and that cell's index in
// the walk's map.
struct WalkStart {
  double x0, y0, x1, y1;
  int ix0, iy0;
  std::int64_t index;
};

// out[i] = ExactWalk(in[i]'s beam and first cell, 'w'), its index in[i].index: the walks' states
// computed together before any of them steps (four divisions a walk, which pipeline there rather
// than wait between the walks' steps), four at a time in AVX2 where the CPU has it (the same
// IEEE divisions, so the same states).
inline void StartExactWalksOneByOne(const WalkStart* in, int n, std::int64_t w, ExactWalk* out) {
  for (int i = 0; i < n; ++i) {
    out[i] = ExactWalk(in[i].x0, in[i].y0, in[i].x1, in[i].y1, in[i].ix0, in[i].iy0, w);
    out[i].index = in[i].index;
  }
}

// Where beams from one sensor end, in grid units and cells: for beam k of 'n', its direction in
// the sensor frame (local_cos[k], local_sin[k]), turned by the sensor's heading (c, s), scaled by
// length[k] from the sensor at (sx, sy) (map frame), then OccupancyGrid::ToGrid and the floor.
// The same operations in the same order as ScanInserter::PrepareScan's, so the same bits.
struct BeamEnds {
  double c, s, sx, sy;                    // the sensor's heading and place
  double cos_yaw, sin_yaw, ox, oy, cell;  // the grid's transform (ToGrid's)
};
inline void PlaceBeamEndsOneByOne(const BeamEnds& e, const double* local_cos,
                                  const double* local_sin, const double* length, int n, double* gx,
                                  double* gy, int* ix, int* iy) {
  for (int k = 0; k < n; ++k) {
    const double dx = e.c * local_cos[k] - e.s * local_sin[k];
    const double dy = e.s * local_cos[k] + e.c * local_sin[k];
    const double tx = (e.sx + length[k] * dx) - e.ox;
    const double ty = (e.sy + length[k] * dy) - e.oy;
    gx[k] = (e.cos_yaw * tx + e.sin_yaw * ty) / e.cell;
    gy[k] = (-e.sin_yaw * tx + e.cos_yaw * ty) / e.cell;
    ix[k] = FloorToInt(gx[k]);
    iy[k] = FloorToInt(gy[k]);
  }
}

// The update of the one cell at 'cell' whose mark is at 'mark' (the raster passes' cells outside
// a whole group): AddClamped(delta[mark]) if marked, the mark cleared. Returns whether it was.
inline int ApplyOneMark(std::uint8_t* mark, float* cell, const Lane delta[3], Lane lo, Lane hi) {
  if (*mark == 0) return 0;
  AddClamped(cell, delta[*mark], lo, hi);
  *mark = 0;
  return 1;
}

// The marked cells of a byte map of the box [min_x, min_x + box_w) x [min_y, min_y + box_h) of
// 'grid' (row-major, a row 'box_w' bytes), each updated once: cell (x, y) gets
// AddClamped(delta[mark]) where its mark is 1 (free) or 2 (occupied), and is left alone where it
// is 0; the marks are cleared. Returns the cells updated. The SSE2 build updates four cells at a
// time (the same arithmetic lane by lane): four from an x that is a multiple of 4, which lie in
// one row of one tile, contiguous and 16-byte aligned, so that rewriting an unmarked cell's own
// bits never touches a page no marked cell is on.
inline std::int64_t ApplyMarkedBox4(OccupancyGrid& grid, std::uint8_t* marks, int min_x, int min_y,
                                    int box_w, int box_h, const Lane delta[3]) {
  float* log_odds = grid.log_odds_data();
  const Lane lo = SetLane(grid.min_log_odds());
  const Lane hi = SetLane(grid.max_log_odds());
  std::int64_t updates = 0;
  const int end_x = min_x + box_w;
  // Row r's marks and cells, by x.
  std::uint8_t* row = nullptr;
  float* cells = nullptr;
  const auto mark = [&](int x) -> std::uint8_t& { return row[x - min_x]; };
  const auto cell = [&](int x) { return cells + OccupancyGrid::ColumnPart(x); };
  const auto one = [&](int x) { updates += ApplyOneMark(&mark(x), cell(x), delta, lo, hi); };
#if ODOLAB_SCAN_INSERTER_SSE2
  const __m128 miss = _mm_shuffle_ps(delta[1], delta[1], 0);
  const __m128 hit = _mm_shuffle_ps(delta[2], delta[2], 0);
  const __m128 low = _mm_shuffle_ps(lo, lo, 0);
  const __m128 high = _mm_shuffle_ps(hi, hi, 0);
  const __m128i ones = _mm_set1_epi32(1), twos = _mm_set1_epi32(2), zero = _mm_setzero_si128();
  const auto four = [&](int x) {
    std::uint32_t word;
    std::memcpy(&word, &mark(x), sizeof word);
    if (word == 0) return;
    const __m128i m = _mm_unpacklo_epi16(
        _mm_unpacklo_epi8(_mm_cvtsi32_si128(static_cast<int>(word)), zero), zero);
    const __m128 is_miss = _mm_castsi128_ps(_mm_cmpeq_epi32(m, ones));
    const __m128 is_hit = _mm_castsi128_ps(_mm_cmpeq_epi32(m, twos));
    const __m128 marked = _mm_or_ps(is_miss, is_hit);
    const __m128 d = _mm_or_ps(_mm_and_ps(is_miss, miss), _mm_and_ps(is_hit, hit));
    float* at = cell(x);
    const __m128 old = _mm_load_ps(at);
    const __m128 sum = _mm_min_ps(_mm_max_ps(_mm_add_ps(old, d), low), high);
    const __m128 signed_zero =
        _mm_or_ps(sum, _mm_and_ps(_mm_cmpeq_ps(sum, _mm_setzero_ps()), _mm_set1_ps(-0.0f)));
    _mm_store_ps(at, _mm_or_ps(_mm_and_ps(marked, signed_zero), _mm_andnot_ps(marked, old)));
    // The marked lanes' count: a 4-bit mask's population (no POPCNT in baseline x86-64).
    updates += (0x4332322132212110ULL >> (4 * _mm_movemask_ps(marked))) & 0xF;
    std::memset(&mark(x), 0, sizeof word);
  };
#endif
  for (int r = 0; r < box_h; ++r) {
    row = marks + static_cast<std::size_t>(r) * box_w;
    cells = log_odds + grid.RowPart(min_y + r);
    int x = min_x;
#if ODOLAB_SCAN_INSERTER_SSE2
    for (; x < end_x && (x & 3) != 0; ++x) one(x);
    // Sixteen marks at a time skip the box's empty stretches.
    for (; x + 16 <= end_x; x += 16) {
      const __m128i group = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&mark(x)));
      if (_mm_movemask_epi8(_mm_cmpeq_epi8(group, zero)) == 0xFFFF) continue;
      four(x);
      four(x + 4);
      four(x + 8);
      four(x + 12);
    }
    for (; x + 4 <= end_x; x += 4) four(x);
#endif
    for (; x < end_x; ++x) one(x);
  }
  return updates;
}

// Four exact walks stepped together (ExactWalk's arithmetic lane by lane, so each the same cells
// as on its own), for walks whose cells only need marking: in SSE2 two lanes to a register, so a
// step of four costs two comparisons and the four border choices' latencies overlap. A lane
// whose walk is done is refilled with the next one; an idle lane stands still at 'idle_index'.
struct ExactWalks4 {
#if ODOLAB_SCAN_INSERTER_SSE2
  __m128d t_max_x[2], t_max_y[2], t_delta_x[2], t_delta_y[2];
  __m128i index[2], step_x[2], step_y[2];
#endif
  // The lanes' state in memory, between Load and Store.
  double lane_t_max_x[4], lane_t_max_y[4], lane_t_delta_x[4], lane_t_delta_y[4];
  std::int64_t lane_index[4], lane_step_x[4], lane_step_y[4];

  void Set(int lane, const ExactWalk& walk) {
#if ODOLAB_SCAN_INSERTER_SSE2
    lane_t_max_x[lane] = _mm_cvtsd_f64(walk.t_max);
    lane_t_max_y[lane] = _mm_cvtsd_f64(_mm_unpackhi_pd(walk.t_max, walk.t_max));
    lane_t_delta_x[lane] = _mm_cvtsd_f64(walk.t_delta);
    lane_t_delta_y[lane] = _mm_cvtsd_f64(_mm_unpackhi_pd(walk.t_delta, walk.t_delta));
#else
    lane_t_max_x[lane] = walk.t_max_x;
    lane_t_max_y[lane] = walk.t_max_y;
    lane_t_delta_x[lane] = walk.t_delta_x;
    lane_t_delta_y[lane] = walk.t_delta_y;
#endif
    lane_index[lane] = walk.index;
    lane_step_x[lane] = walk.step_x;
    lane_step_y[lane] = walk.step_y;
  }
  void SetIdle(int lane, int idle_index) {
    lane_t_max_x[lane] = lane_t_max_y[lane] = 0.0;
    lane_t_delta_x[lane] = lane_t_delta_y[lane] = 0.0;
    lane_index[lane] = idle_index;
    lane_step_x[lane] = lane_step_y[lane] = 0;
  }
#if ODOLAB_SCAN_INSERTER_SSE2
  void Load() {
    for (int p = 0; p < 2; ++p) {
      t_max_x[p] = _mm_loadu_pd(lane_t_max_x + 2 * p);
      t_max_y[p] = _mm_loadu_pd(lane_t_max_y + 2 * p);
      t_delta_x[p] = _mm_loadu_pd(lane_t_delta_x + 2 * p);
      t_delta_y[p] = _mm_loadu_pd(lane_t_delta_y + 2 * p);
      index[p] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lane_index + 2 * p));
      step_x[p] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lane_step_x + 2 * p));
      step_y[p] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lane_step_y + 2 * p));
    }
  }
  void Store() {
    for (int p = 0; p < 2; ++p) {
      _mm_storeu_pd(lane_t_max_x + 2 * p, t_max_x[p]);
      _mm_storeu_pd(lane_t_max_y + 2 * p, t_max_y[p]);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(lane_index + 2 * p), index[p]);
    }
  }
  // Marks the four lanes' cells with 'value', then steps each lane once.
  void MarkAndStep(std::uint8_t* marks, std::uint8_t value) {
    for (int p = 0; p < 2; ++p) {
      marks[_mm_cvtsi128_si64(index[p])] = value;
      marks[_mm_cvtsi128_si64(_mm_unpackhi_epi64(index[p], index[p]))] = value;
      const __m128d across = _mm_cmplt_pd(t_max_x[p], t_max_y[p]);
      t_max_x[p] = _mm_add_pd(t_max_x[p], _mm_and_pd(across, t_delta_x[p]));
      t_max_y[p] = _mm_add_pd(t_max_y[p], _mm_andnot_pd(across, t_delta_y[p]));
      const __m128i x = _mm_castpd_si128(across);
      index[p] = _mm_add_epi64(
          index[p], _mm_or_si128(_mm_and_si128(x, step_x[p]), _mm_andnot_si128(x, step_y[p])));
    }
  }
#else
  void Load() {}
  void Store() {}
  void MarkAndStep(std::uint8_t* marks, std::uint8_t value) {
    for (int lane = 0; lane < 4; ++lane) {
      marks[lane_index[lane]] = value;
      const bool across = lane_t_max_x[lane] < lane_t_max_y[lane];
      lane_t_max_x[lane] += across ? lane_t_delta_x[lane] : 0.0;
      lane_t_max_y[lane] += across ? 0.0 : lane_t_delta_y[lane];
      lane_index[lane] += across ? lane_step_x[lane] : lane_step_y[lane];
    }
  }
#endif
};

// Marks with 'value' every cell of a sequence of exact walks, four at a time, a lane whose walk
// ends taking the next: 'next(walk, count)' sets the next walk and its cell count (at least 1)
// and returns true, or returns false when there are no more. An idle lane marks
// marks[idle_index], which is left as it was found only if the caller clears it.
template <typename Next>
void MarkExactWalks4(std::uint8_t* marks, int idle_index, std::uint8_t value, Next&& next) {
  constexpr int kNone = std::numeric_limits<int>::max();
  ExactWalks4 walks;
  int remaining[4];
  const auto refill = [&](int lane) {
    ExactWalk walk(0.0, 0.0, 0.0, 0.0, 0, 0, 0);
    int count = 0;
    if (next(walk, count)) {
      walks.Set(lane, walk);
      remaining[lane] = count;
      return true;
    }
    walks.SetIdle(lane, idle_index);
    remaining[lane] = kNone;
    return false;
  };
  int active = 0;
  for (int lane = 0; lane < 4; ++lane) active += refill(lane);
  walks.Load();
  while (active > 0) {
    const int steps =
        std::min(std::min(remaining[0], remaining[1]), std::min(remaining[2], remaining[3]));
    for (int i = 0; i < steps; ++i) walks.MarkAndStep(marks, value);
    walks.Store();
    for (int lane = 0; lane < 4; ++lane) {
      if (remaining[lane] == kNone) continue;
      remaining[lane] -= steps;
      if (remaining[lane] == 0 && !refill(lane)) --active;
    }
    walks.Load();
  }
}

#if ODOLAB_SCAN_INSERTER_AVX2
// Whether this CPU runs AVX2 (and POPCNT, which every AVX2 CPU has; asked once).
inline bool HaveAvx2() {
  static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  return have;
}

// The update of the eight cells at 'cells' whose marks are at 'marks' (ApplyMarkedBox8Avx2's
// step): AddClamped lane by lane where marked, the others' bits rewritten as they were; the marks
// cleared. Returns the cells updated.
__attribute__((target("avx2,popcnt"))) inline int ApplyEightMarks(std::uint8_t* marks, float* cells,
                                                                  const Lane delta[3], Lane lo,
                                                                  Lane hi) {
  std::uint64_t word;
  std::memcpy(&word, marks, sizeof word);
  if (word == 0) return 0;
  const __m256i m = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(static_cast<long long>(word)));
  const __m256 is_miss = _mm256_castsi256_ps(_mm256_cmpeq_epi32(m, _mm256_set1_epi32(1)));
  const __m256 is_hit = _mm256_castsi256_ps(_mm256_cmpeq_epi32(m, _mm256_set1_epi32(2)));
  const __m256 marked = _mm256_or_ps(is_miss, is_hit);
  const __m256 d = _mm256_or_ps(_mm256_and_ps(is_miss, _mm256_broadcastss_ps(delta[1])),
                                _mm256_and_ps(is_hit, _mm256_broadcastss_ps(delta[2])));
  const __m256 old = _mm256_load_ps(cells);
  const __m256 sum = _mm256_min_ps(_mm256_max_ps(_mm256_add_ps(old, d), _mm256_broadcastss_ps(lo)),
                                   _mm256_broadcastss_ps(hi));
  const __m256 signed_zero = _mm256_or_ps(
      sum,
      _mm256_and_ps(_mm256_cmp_ps(sum, _mm256_setzero_ps(), _CMP_EQ_OQ), _mm256_set1_ps(-0.0f)));
  _mm256_store_ps(cells,
                  _mm256_or_ps(_mm256_and_ps(marked, signed_zero), _mm256_andnot_ps(marked, old)));
  std::memset(marks, 0, sizeof word);
  return __builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(marked)));
}

// ApplyMarkedBox4's updates, eight cells at a time in AVX2 (the same arithmetic lane by lane):
// eight from an x that is a multiple of 8, which lie in one row of one tile, contiguous and 32-byte
// aligned.
__attribute__((target("avx2,popcnt"))) inline std::int64_t ApplyMarkedBox8Avx2(
    OccupancyGrid& grid, std::uint8_t* marks, int min_x, int min_y, int box_w, int box_h,
    const Lane delta[3]) {
  static_assert(OccupancyGrid::kTileSide % 8 == 0);
  float* log_odds = grid.log_odds_data();
  const Lane lo = SetLane(grid.min_log_odds());
  const Lane hi = SetLane(grid.max_log_odds());
  std::int64_t updates = 0;
  const int end_x = min_x + box_w;
  std::uint8_t* row = nullptr;
  float* cells = nullptr;
  const auto mark = [&](int x) -> std::uint8_t& { return row[x - min_x]; };
  const auto cell = [&](int x) { return cells + OccupancyGrid::ColumnPart(x); };
  const auto one = [&](int x) { updates += ApplyOneMark(&mark(x), cell(x), delta, lo, hi); };
  for (int r = 0; r < box_h; ++r) {
    row = marks + static_cast<std::size_t>(r) * box_w;
    cells = log_odds + grid.RowPart(min_y + r);
    int x = min_x;
    for (; x < end_x && (x & 7) != 0; ++x) one(x);
    // Thirty-two marks at a time skip the box's empty stretches.
    for (; x + 32 <= end_x; x += 32) {
      const __m256i group = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&mark(x)));
      if (_mm256_testz_si256(group, group)) continue;
      for (int g = x; g < x + 32; g += 8) {
        updates += ApplyEightMarks(&mark(g), cell(g), delta, lo, hi);
      }
    }
    for (; x + 8 <= end_x; x += 8) updates += ApplyEightMarks(&mark(x), cell(x), delta, lo, hi);
    for (; x < end_x; ++x) one(x);
  }
  return updates;
}

// PlaceBeamEndsOneByOne, four beams at a time (its operations lane by lane: no fused
// multiply-add, which this target does not enable, and the truncating conversion for the floor).
__attribute__((target("avx2"))) inline void PlaceBeamEndsAvx2(
    const BeamEnds& e, const double* local_cos, const double* local_sin, const double* length,
    int n, double* gx, double* gy, int* ix, int* iy) {
  const int whole = n - n % 4;
  const __m256d c = _mm256_set1_pd(e.c), s = _mm256_set1_pd(e.s);
  const __m256d sx = _mm256_set1_pd(e.sx), sy = _mm256_set1_pd(e.sy);
  const __m256d cy = _mm256_set1_pd(e.cos_yaw), sn = _mm256_set1_pd(e.sin_yaw);
  const __m256d neg_sn = _mm256_set1_pd(-e.sin_yaw);
  const __m256d ox = _mm256_set1_pd(e.ox), oy = _mm256_set1_pd(e.oy);
  const __m256d cell = _mm256_set1_pd(e.cell);
  for (int k = 0; k < whole; k += 4) {
    const __m256d lc = _mm256_loadu_pd(local_cos + k);
    const __m256d ls = _mm256_loadu_pd(local_sin + k);
    const __m256d len = _mm256_loadu_pd(length + k);
    const __m256d dx = _mm256_sub_pd(_mm256_mul_pd(c, lc), _mm256_mul_pd(s, ls));
    const __m256d dy = _mm256_add_pd(_mm256_mul_pd(s, lc), _mm256_mul_pd(c, ls));
    const __m256d tx = _mm256_sub_pd(_mm256_add_pd(sx, _mm256_mul_pd(len, dx)), ox);
    const __m256d ty = _mm256_sub_pd(_mm256_add_pd(sy, _mm256_mul_pd(len, dy)), oy);
    const __m256d x =
        _mm256_div_pd(_mm256_add_pd(_mm256_mul_pd(cy, tx), _mm256_mul_pd(sn, ty)), cell);
    const __m256d y =
        _mm256_div_pd(_mm256_add_pd(_mm256_mul_pd(neg_sn, tx), _mm256_mul_pd(cy, ty)), cell);
    _mm256_storeu_pd(gx + k, x);
    _mm256_storeu_pd(gy + k, y);
    // The floor: the truncation, less one where it lies above (a negative fraction).
    const __m256d one = _mm256_set1_pd(1.0);
    const __m128i fx = _mm256_cvttpd_epi32(x);
    const __m128i fy = _mm256_cvttpd_epi32(y);
    const __m128i above_x = _mm256_cvtpd_epi32(
        _mm256_and_pd(_mm256_cmp_pd(x, _mm256_cvtepi32_pd(fx), _CMP_LT_OQ), one));
    const __m128i above_y = _mm256_cvtpd_epi32(
        _mm256_and_pd(_mm256_cmp_pd(y, _mm256_cvtepi32_pd(fy), _CMP_LT_OQ), one));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(ix + k), _mm_sub_epi32(fx, above_x));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(iy + k), _mm_sub_epi32(fy, above_y));
  }
  PlaceBeamEndsOneByOne(e, local_cos + whole, local_sin + whole, length + whole, n - whole,
                        gx + whole, gy + whole, ix + whole, iy + whole);
}

// StartExactWalksOneByOne's states, four walks at a time: each lane ExactWalk's constructor's
// operations (the differences, |d| by the sign bit cleared, the four divisions, +inf where a
// difference is zero).
__attribute__((target("avx2"))) inline void StartExactWalksAvx2(const WalkStart* in, int n,
                                                                std::int64_t w, ExactWalk* out) {
  const int whole = n - n % 4;
  const __m256d zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d inf = _mm256_set1_pd(std::numeric_limits<double>::infinity());
  const __m256d sign = _mm256_set1_pd(-0.0);
  for (int i = 0; i < whole; i += 4) {
    const WalkStart* s = in + i;
    const __m256d x0 = _mm256_set_pd(s[3].x0, s[2].x0, s[1].x0, s[0].x0);
    const __m256d y0 = _mm256_set_pd(s[3].y0, s[2].y0, s[1].y0, s[0].y0);
    const __m256d x1 = _mm256_set_pd(s[3].x1, s[2].x1, s[1].x1, s[0].x1);
    const __m256d y1 = _mm256_set_pd(s[3].y1, s[2].y1, s[1].y1, s[0].y1);
    const __m256d dx = _mm256_sub_pd(x1, x0);
    const __m256d dy = _mm256_sub_pd(y1, y0);
    const __m256d x_positive = _mm256_cmp_pd(dx, zero, _CMP_GT_OQ);
    const __m256d y_positive = _mm256_cmp_pd(dy, zero, _CMP_GT_OQ);
    const __m256d x_zero = _mm256_cmp_pd(dx, zero, _CMP_EQ_OQ);
    const __m256d y_zero = _mm256_cmp_pd(dy, zero, _CMP_EQ_OQ);
    // The border ahead: ix0 + 1 moving up, ix0 moving down (as an int, then a double).
    const __m256d ix = _mm256_cvtepi32_pd(_mm_set_epi32(s[3].ix0, s[2].ix0, s[1].ix0, s[0].ix0));
    const __m256d iy = _mm256_cvtepi32_pd(_mm_set_epi32(s[3].iy0, s[2].iy0, s[1].iy0, s[0].iy0));
    const __m256d border_x = _mm256_add_pd(ix, _mm256_and_pd(x_positive, one));
    const __m256d border_y = _mm256_add_pd(iy, _mm256_and_pd(y_positive, one));
    const __m256d delta_x =
        _mm256_blendv_pd(_mm256_div_pd(one, _mm256_andnot_pd(sign, dx)), inf, x_zero);
    const __m256d delta_y =
        _mm256_blendv_pd(_mm256_div_pd(one, _mm256_andnot_pd(sign, dy)), inf, y_zero);
    const __m256d max_x =
        _mm256_blendv_pd(_mm256_div_pd(_mm256_sub_pd(border_x, x0), dx), inf, x_zero);
    const __m256d max_y =
        _mm256_blendv_pd(_mm256_div_pd(_mm256_sub_pd(border_y, y0), dy), inf, y_zero);
    alignas(32) double mx[4], my[4], ddx[4], ddy[4];
    _mm256_store_pd(mx, max_x);
    _mm256_store_pd(my, max_y);
    _mm256_store_pd(ddx, delta_x);
    _mm256_store_pd(ddy, delta_y);
    const int up_x = _mm256_movemask_pd(x_positive);
    const int up_y = _mm256_movemask_pd(y_positive);
    for (int k = 0; k < 4; ++k) {
      ExactWalk& walk = out[i + k];
      walk.t_max = _mm_set_pd(my[k], mx[k]);
      walk.t_delta = _mm_set_pd(ddy[k], ddx[k]);
      walk.step_x = (up_x >> k & 1) ? 1 : -1;
      walk.step_y = (up_y >> k & 1) ? w : -w;
      walk.index = s[k].index;
    }
  }
  StartExactWalksOneByOne(in + whole, n - whole, w, out + whole);
}

// MarkExactWalks4's marks, eight walks at a time in AVX2: two registers of four lanes, so a step
// of eight costs two comparisons and the two groups' border choices overlap. Each lane does
// ExactWalks4::MarkAndStep's operations (cmpltpd, the masked adds, the chosen index step), so
// every walk marks the same cells; as all walks mark the same value, which lane takes which walk
// does not change the map. A lane whose walk ends takes the next one in place (blends into the
// registers), the other lanes' state never leaving them.
struct ExactWalks8 {
  __m256d t_max_x[2], t_max_y[2], t_delta_x[2], t_delta_y[2];
  __m256i index[2], step_x[2], step_y[2];

  // Lane 'lane' set to 'walk' (or, with 'walk' null, to stand still at 'idle_index'): both
  // registers blended, one with an empty mask, so that no register is indexed at run time (which
  // would keep them all in memory).
  __attribute__((target("avx2"))) void Set(int lane, const ExactWalk* walk,
                                           std::int64_t idle_index) {
    alignas(32) static constexpr std::int64_t kMasks[8][8] = {
        {-1, 0, 0, 0, 0, 0, 0, 0}, {0, -1, 0, 0, 0, 0, 0, 0}, {0, 0, -1, 0, 0, 0, 0, 0},
        {0, 0, 0, -1, 0, 0, 0, 0}, {0, 0, 0, 0, -1, 0, 0, 0}, {0, 0, 0, 0, 0, -1, 0, 0},
        {0, 0, 0, 0, 0, 0, -1, 0}, {0, 0, 0, 0, 0, 0, 0, -1}};
    const __m256d zero = _mm256_setzero_pd();
    const __m256d tx = walk ? _mm256_broadcastsd_pd(walk->t_max) : zero;
    const __m256d ty =
        walk ? _mm256_broadcastsd_pd(_mm_unpackhi_pd(walk->t_max, walk->t_max)) : zero;
    const __m256d dx = walk ? _mm256_broadcastsd_pd(walk->t_delta) : zero;
    const __m256d dy =
        walk ? _mm256_broadcastsd_pd(_mm_unpackhi_pd(walk->t_delta, walk->t_delta)) : zero;
    const __m256i at = _mm256_set1_epi64x(walk ? walk->index : idle_index);
    const __m256i sx = _mm256_set1_epi64x(walk ? walk->step_x : 0);
    const __m256i sy = _mm256_set1_epi64x(walk ? walk->step_y : 0);
    for (int p = 0; p < 2; ++p) {
      const __m256i mask =
          _mm256_load_si256(reinterpret_cast<const __m256i*>(kMasks[lane] + 4 * p));
      const __m256d m = _mm256_castsi256_pd(mask);
      t_max_x[p] = _mm256_blendv_pd(t_max_x[p], tx, m);
      t_max_y[p] = _mm256_blendv_pd(t_max_y[p], ty, m);
      t_delta_x[p] = _mm256_blendv_pd(t_delta_x[p], dx, m);
      t_delta_y[p] = _mm256_blendv_pd(t_delta_y[p], dy, m);
      index[p] = _mm256_blendv_epi8(index[p], at, mask);
      step_x[p] = _mm256_blendv_epi8(step_x[p], sx, mask);
      step_y[p] = _mm256_blendv_epi8(step_y[p], sy, mask);
    }
  }
  // Marks the eight lanes' cells with 'value', then steps each lane once.
  __attribute__((target("avx2"))) void MarkAndStep(std::uint8_t* marks, std::uint8_t value) {
    for (int p = 0; p < 2; ++p) {
      const __m128i low = _mm256_castsi256_si128(index[p]);
      const __m128i high = _mm256_extracti128_si256(index[p], 1);
      marks[_mm_cvtsi128_si64(low)] = value;
      marks[_mm_extract_epi64(low, 1)] = value;
      marks[_mm_cvtsi128_si64(high)] = value;
      marks[_mm_extract_epi64(high, 1)] = value;
      const __m256d across = _mm256_cmp_pd(t_max_x[p], t_max_y[p], _CMP_LT_OS);  // cmpltpd's
      t_max_x[p] = _mm256_add_pd(t_max_x[p], _mm256_and_pd(across, t_delta_x[p]));
      t_max_y[p] = _mm256_add_pd(t_max_y[p], _mm256_andnot_pd(across, t_delta_y[p]));
      index[p] = _mm256_add_epi64(
          index[p], _mm256_blendv_epi8(step_y[p], step_x[p], _mm256_castpd_si256(across)));
    }
  }
};

template <typename Next>
__attribute__((target("avx2"))) void MarkExactWalks8Avx2(std::uint8_t* marks, int idle_index,
                                                         std::uint8_t value, Next&& next) {
  constexpr int kLanes = 8;
  constexpr int kNone = std::numeric_limits<int>::max();
  ExactWalks8 walks;
  for (int p = 0; p < 2; ++p) {
    walks.t_max_x[p] = walks.t_max_y[p] = walks.t_delta_x[p] = walks.t_delta_y[p] =
        _mm256_setzero_pd();
    walks.index[p] = walks.step_x[p] = walks.step_y[p] = _mm256_setzero_si256();
  }
  // A lane whose walk ends (0 cells left) takes the next, or stands still (kNone cells left,
  // which no scan's steps exhaust) when there is none. The lanes' counts are one register, so a
  // round (the steps until the first walk ends) finds its length and the lanes that end without
  // a branch per lane.
  alignas(32) static constexpr std::int32_t kLaneMasks[8][8] = {
      {-1, 0, 0, 0, 0, 0, 0, 0}, {0, -1, 0, 0, 0, 0, 0, 0}, {0, 0, -1, 0, 0, 0, 0, 0},
      {0, 0, 0, -1, 0, 0, 0, 0}, {0, 0, 0, 0, -1, 0, 0, 0}, {0, 0, 0, 0, 0, -1, 0, 0},
      {0, 0, 0, 0, 0, 0, -1, 0}, {0, 0, 0, 0, 0, 0, 0, -1}};
  __m256i remaining = _mm256_setzero_si256();
  int ended = 0xFF;  // the lanes to refill
  int active = kLanes;
  bool more = true;
  for (;;) {
    for (; ended != 0; ended &= ended - 1) {
      const int lane = __builtin_ctz(static_cast<unsigned>(ended));
      ExactWalk walk;
      int count = kNone;
      if (more && next(walk, count)) {
        walks.Set(lane, &walk, idle_index);
      } else {
        more = false;
        count = kNone;
        walks.Set(lane, nullptr, idle_index);
        --active;
      }
      remaining =
          _mm256_blendv_epi8(remaining, _mm256_set1_epi32(count),
                             _mm256_load_si256(reinterpret_cast<const __m256i*>(kLaneMasks[lane])));
    }
    if (active == 0) break;
    __m256i least = _mm256_min_epi32(remaining, _mm256_permute2x128_si256(remaining, remaining, 1));
    least = _mm256_min_epi32(least, _mm256_shuffle_epi32(least, 0x4E));
    least = _mm256_min_epi32(least, _mm256_shuffle_epi32(least, 0xB1));
    const int steps = _mm256_cvtsi256_si32(least);
    for (int i = 0; i < steps; ++i) walks.MarkAndStep(marks, value);
    remaining = _mm256_sub_epi32(remaining, _mm256_set1_epi32(steps));
    ended = _mm256_movemask_ps(
        _mm256_castsi256_ps(_mm256_cmpeq_epi32(remaining, _mm256_setzero_si256())));
  }
}
#endif

// ApplyMarkedBox4's updates by the fastest route this CPU has (the same cells).
inline std::int64_t ApplyMarkedBox(OccupancyGrid& grid, std::uint8_t* marks, int min_x, int min_y,
                                   int box_w, int box_h, const Lane delta[3]) {
#if ODOLAB_SCAN_INSERTER_AVX2
  if (HaveAvx2()) return ApplyMarkedBox8Avx2(grid, marks, min_x, min_y, box_w, box_h, delta);
#endif
  return ApplyMarkedBox4(grid, marks, min_x, min_y, box_w, box_h, delta);
}

// PlaceBeamEndsOneByOne's ends by the fastest route this CPU has (the same bits).
inline void PlaceBeamEnds(const BeamEnds& e, const double* local_cos, const double* local_sin,
                          const double* length, int n, double* gx, double* gy, int* ix, int* iy) {
#if ODOLAB_SCAN_INSERTER_AVX2
  if (HaveAvx2()) {
    PlaceBeamEndsAvx2(e, local_cos, local_sin, length, n, gx, gy, ix, iy);
    return;
  }
#endif
  PlaceBeamEndsOneByOne(e, local_cos, local_sin, length, n, gx, gy, ix, iy);
}

// StartExactWalksOneByOne's states by the fastest route this CPU has (the same states).
inline void StartExactWalks(const WalkStart* in, int n, std::int64_t w, ExactWalk* out) {
#if ODOLAB_SCAN_INSERTER_AVX2
  if (HaveAvx2()) {
    StartExactWalksAvx2(in, n, w, out);
    return;
  }
#endif
  StartExactWalksOneByOne(in, n, w, out);
}

// MarkExactWalks4's marks by the fastest route this CPU has (the same marks either way).
template <typename Next>
void MarkExactWalks(std::uint8_t* marks, int idle_index, std::uint8_t value, Next&& next) {
#if ODOLAB_SCAN_INSERTER_AVX2
  if (HaveAvx2()) {
    MarkExactWalks8Avx2(marks, idle_index, value, next);
    return;
  }
#endif
  MarkExactWalks4(marks, idle_index, value, next);
}

}  // namespace odolab::mapper::scan_kernels

#endif  // ODOLAB_MAPPER_SCAN_KERNELS_H_

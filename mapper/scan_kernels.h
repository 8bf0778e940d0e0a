// The scan inserter's inner loops' parts (mapper/scan_inserter.cc), in a header of their own so
// that the mapper benchmark can time each against the whole (README "Benchmarks": the walk's
// dependency chain and the cell updates' throughput, the two limits of the `default` preset).
// Not an interface: only the inserter and its benchmark include it.
#ifndef ODOLAB_MAPPER_SCAN_KERNELS_H_
#define ODOLAB_MAPPER_SCAN_KERNELS_H_

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#if !defined(ODOLAB_PORTABLE) && defined(__SSE2__)
#include <emmintrin.h>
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
// steps on request. The next border crossed is x if t_max_x < t_max_y; as both outcomes are coin
// tosses the choice is a mask, not a branch (adding 0.0 to a positive t_max leaves it unchanged,
// as the reference's 'if' does).
struct ExactWalk {
  int index;
#if ODOLAB_SCAN_INSERTER_SSE2
  __m128d t_max, t_delta;  // lane 0: x, lane 1: y
#else
  double t_max_x, t_max_y, t_delta_x, t_delta_y;
#endif
  int step_x, step_y;

  ExactWalk(double x0, double y0, double x1, double y1, int ix0, int iy0, int w) {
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
    const int x_mask = -(_mm_movemask_pd(across_x) & 1);
#else
    const bool across = t_max_x < t_max_y;
    // Both lanes add, one of them +0.0, as the masked SSE add does.
    t_max_x += across ? t_delta_x : 0.0;
    t_max_y += across ? 0.0 : t_delta_y;
    const int x_mask = -static_cast<int>(across);
#endif
    index += (step_x & x_mask) | (step_y & ~x_mask);
  }
};

}  // namespace odolab::mapper::scan_kernels

#endif  // ODOLAB_MAPPER_SCAN_KERNELS_H_

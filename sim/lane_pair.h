// Pair: two doubles in the two lanes of one SSE2 register (GCC's vector extensions), for two
// independent evaluations of the same arithmetic side by side. IEEE sums, products, quotients
// and square roots round lane by lane, so each lane gives the bits its scalar evaluation gives,
// for half the square roots and divisions issued. Without SSE2 (ODOLAB_PORTABLE) the compiler
// does the lanes one after the other.
//
// Memory: a 16-byte load of two doubles that were just stored one by one (or by stores of other
// widths or offsets) cannot be forwarded from the store buffer and waits for both stores to
// retire, some 10-20 cycles on a chain that is otherwise a few multiplies. So pair values from
// registers (Pair{a, b} of values just computed), store a Pair as one whole vector where it will
// be read back as one (the wheels' travel, DriveState's wheel speeds at a 16-byte boundary), and
// do not build one by writing its lanes in memory. Removing these stalls (with the forces'
// evaluation inline beside them) made the calibration step 1.27x faster (README, "Benchmarks").
#ifndef ODOLAB_SIM_LANE_PAIR_H_
#define ODOLAB_SIM_LANE_PAIR_H_

#include <cmath>

#if !defined(ODOLAB_PORTABLE) && defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace odolab::sim {

using Pair = double __attribute__((vector_size(16)));
// Each lane all ones where a comparison of two Pairs holds, else zero.
using PairMask = long long __attribute__((vector_size(16)));

[[gnu::always_inline]] inline Pair Splat(double x) { return Pair{x, x}; }

[[gnu::always_inline]] inline Pair SqrtPair(Pair x) {
#if !defined(ODOLAB_PORTABLE) && defined(__SSE2__)
  return Pair(_mm_sqrt_pd(__m128d(x)));
#else
  return Pair{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}

[[gnu::always_inline]] inline Pair AbsPair(Pair x) { return Pair{std::abs(x[0]), std::abs(x[1])}; }

// Lane by lane: 'mask' ? a : b.
[[gnu::always_inline]] inline Pair SelectPair(PairMask mask, Pair a, Pair b) {
  return Pair((mask & PairMask(a)) | (~mask & PairMask(b)));
}

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_LANE_PAIR_H_

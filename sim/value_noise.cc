#include "sim/value_noise.h"

#include <cmath>

#include "sim/rng.h"

namespace odolab::sim {
namespace {

template <typename T>
T Smoothstep(T t) {
  return t * t * (3.0 - 2.0 * t);
}

double Root(double x) { return std::sqrt(x); }
Pair Root(Pair x) { return SqrtPair(x); }

// The node values blended with the smoothstep weights of 'w' and divided by the root of the
// weights' squares (unit variance, see the header): one point's, or each lane's of a Pair.
template <typename T>
T Blend1(T w, T v0, T v1) {
  const T blend = (1.0 - w) * v0 + w * v1;
  return blend / Root((1.0 - w) * (1.0 - w) + w * w);
}

template <typename T>
T Blend2(T wx, T wy, T v0, T v1, T v2, T v3) {
  const T blend = (1 - wx) * (1 - wy) * v0 + wx * (1 - wy) * v1 + (1 - wx) * wy * v2 + wx * wy * v3;
  const T norm_x = (1 - wx) * (1 - wx) + wx * wx;
  const T norm_y = (1 - wy) * (1 - wy) + wy * wy;
  return blend / Root(norm_x * norm_y);
}

// Refills 'square' with the nodes of the square (i, j) unless it holds them.
void Refill(std::uint64_t seed, std::int64_t i, std::int64_t j, LatticeSquare& square) {
  if (square.valid && square.i == i && square.j == j) return;
  square = {true,
            i,
            j,
            {LatticeValue(seed, i, j), LatticeValue(seed, i + 1, j), LatticeValue(seed, i, j + 1),
             LatticeValue(seed, i + 1, j + 1)}};
}

// Refills 'square' with the nodes (i, 0) and (i + 1, 0) unless it holds them.
void Refill1(std::uint64_t seed, std::int64_t i, LatticeSquare& square) {
  if (square.valid && square.i == i && square.j == 0) return;
  square = {true, i, 0, {LatticeValue(seed, i, 0), LatticeValue(seed, i + 1, 0), 0.0, 0.0}};
}

}  // namespace

double LatticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  // A stateless hash of (seed, i, j) (splitmix64 finaliser) to a uniform value of variance 1.
  const std::uint64_t z = Mix64(seed ^ (static_cast<std::uint64_t>(i) * kGoldenGamma) ^
                                (static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4fULL));
  const double uniform = static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
  return std::sqrt(12.0) * (uniform - 0.5);
}

double ValueNoise1(std::uint64_t seed, double t) {
  LatticeSquare square;
  return ValueNoise1(seed, t, square);
}

double ValueNoise1(std::uint64_t seed, double t, LatticeSquare& square) {
  const double f = std::floor(t);
  const auto i = static_cast<std::int64_t>(f);
  Refill1(seed, i, square);
  return Blend1(Smoothstep(t - f), square.values[0], square.values[1]);
}

double ValueNoise2(std::uint64_t seed, double x, double y) {
  LatticeSquare square;
  return ValueNoise2(seed, x, y, square);
}

double ValueNoise2(std::uint64_t seed, double x, double y, LatticeSquare& square) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx);
  const auto j = static_cast<std::int64_t>(fy);
  Refill(seed, i, j, square);
  const double* v = square.values;
  return Blend2(Smoothstep(x - fx), Smoothstep(y - fy), v[0], v[1], v[2], v[3]);
}

Pair ValueNoise2Pair(std::uint64_t seed, Pair x, Pair y, LatticeSquare& square_0,
                     LatticeSquare& square_1) {
  const Pair fx{std::floor(x[0]), std::floor(x[1])};
  const Pair fy{std::floor(y[0]), std::floor(y[1])};
  Refill(seed, static_cast<std::int64_t>(fx[0]), static_cast<std::int64_t>(fy[0]), square_0);
  Refill(seed, static_cast<std::int64_t>(fx[1]), static_cast<std::int64_t>(fy[1]), square_1);
  const double* a = square_0.values;
  const double* b = square_1.values;
  return Blend2(Smoothstep(x - fx), Smoothstep(y - fy), Pair{a[0], b[0]}, Pair{a[1], b[1]},
                Pair{a[2], b[2]}, Pair{a[3], b[3]});
}

Pair ValueNoise1Pair(const std::array<std::uint64_t, 2>& seeds, Pair t, LatticeSquare& square_0,
                     LatticeSquare& square_1) {
  const Pair f{std::floor(t[0]), std::floor(t[1])};
  Refill1(seeds[0], static_cast<std::int64_t>(f[0]), square_0);
  Refill1(seeds[1], static_cast<std::int64_t>(f[1]), square_1);
  return Blend1(Smoothstep(t - f), Pair{square_0.values[0], square_1.values[0]},
                Pair{square_0.values[1], square_1.values[1]});
}

}  // namespace odolab::sim

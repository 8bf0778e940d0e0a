#include "sim/value_noise.h"

#include <cmath>

#include "sim/rng.h"

namespace odolab::sim {
namespace {

template <typename T>
T Smoothstep(T t) {
  return t * t * (3.0 - 2.0 * t);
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
  const double w = Smoothstep(t - f);
  const double blend = (1.0 - w) * square.values[0] + w * square.values[1];
  return blend / std::sqrt((1.0 - w) * (1.0 - w) + w * w);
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
  const double wx = Smoothstep(x - fx);
  const double wy = Smoothstep(y - fy);
  const double blend = (1 - wx) * (1 - wy) * square.values[0] + wx * (1 - wy) * square.values[1] +
                       (1 - wx) * wy * square.values[2] + wx * wy * square.values[3];
  const double norm_x = (1 - wx) * (1 - wx) + wx * wx;
  const double norm_y = (1 - wy) * (1 - wy) + wy * wy;
  return blend / std::sqrt(norm_x * norm_y);
}

Pair ValueNoise2Pair(std::uint64_t seed, Pair x, Pair y, LatticeSquare& square_0,
                     LatticeSquare& square_1) {
  const Pair fx{std::floor(x[0]), std::floor(x[1])};
  const Pair fy{std::floor(y[0]), std::floor(y[1])};
  Refill(seed, static_cast<std::int64_t>(fx[0]), static_cast<std::int64_t>(fy[0]), square_0);
  Refill(seed, static_cast<std::int64_t>(fx[1]), static_cast<std::int64_t>(fy[1]), square_1);
  const Pair wx = Smoothstep(x - fx);
  const Pair wy = Smoothstep(y - fy);
  const Pair v0{square_0.values[0], square_1.values[0]};
  const Pair v1{square_0.values[1], square_1.values[1]};
  const Pair v2{square_0.values[2], square_1.values[2]};
  const Pair v3{square_0.values[3], square_1.values[3]};
  const Pair blend =
      (1 - wx) * (1 - wy) * v0 + wx * (1 - wy) * v1 + (1 - wx) * wy * v2 + wx * wy * v3;
  const Pair norm_x = (1 - wx) * (1 - wx) + wx * wx;
  const Pair norm_y = (1 - wy) * (1 - wy) + wy * wy;
  return blend / SqrtPair(norm_x * norm_y);
}

Pair ValueNoise1Pair(const std::array<std::uint64_t, 2>& seeds, Pair t, LatticeSquare& square_0,
                     LatticeSquare& square_1) {
  const Pair f{std::floor(t[0]), std::floor(t[1])};
  Refill1(seeds[0], static_cast<std::int64_t>(f[0]), square_0);
  Refill1(seeds[1], static_cast<std::int64_t>(f[1]), square_1);
  const Pair w = Smoothstep(t - f);
  const Pair blend = (1.0 - w) * Pair{square_0.values[0], square_1.values[0]} +
                     w * Pair{square_0.values[1], square_1.values[1]};
  return blend / SqrtPair((1.0 - w) * (1.0 - w) + w * w);
}

}  // namespace odolab::sim

#include "sim/value_noise.h"

#include <cmath>

#include "sim/rng.h"

namespace odolab::sim {
namespace {

double Smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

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
  if (!square.valid || square.i != i || square.j != 0) {
    square = {true, i, 0, {LatticeValue(seed, i, 0), LatticeValue(seed, i + 1, 0), 0.0, 0.0}};
  }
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
  if (!square.valid || square.i != i || square.j != j) {
    square = {true,
              i,
              j,
              {LatticeValue(seed, i, j), LatticeValue(seed, i + 1, j), LatticeValue(seed, i, j + 1),
               LatticeValue(seed, i + 1, j + 1)}};
  }
  const double wx = Smoothstep(x - fx);
  const double wy = Smoothstep(y - fy);
  const double blend = (1 - wx) * (1 - wy) * square.values[0] + wx * (1 - wy) * square.values[1] +
                       (1 - wx) * wy * square.values[2] + wx * wy * square.values[3];
  const double norm_x = (1 - wx) * (1 - wx) + wx * wx;
  const double norm_y = (1 - wy) * (1 - wy) + wy * wy;
  return blend / std::sqrt(norm_x * norm_y);
}

}  // namespace odolab::sim

// Seeded smooth value noise of unit variance at EVERY point, in one and two dimensions: the one
// random field behind the friction variation over space, the floor's roughness and the tyres'
// contact-patch wander.
//
// Independent uniform values of variance 1 sit on a unit lattice (a pure hash of the seed and
// the node); between nodes they are blended with smoothstep weights w and the blend is divided by
// sqrt(sum w^2), so the result is a unit-variance combination of independent values everywhere
// (plain bilinear interpolation would give a variance of 0.25 to 1 in 2D, 0.5 to 1 in 1D). The
// field is C1: smoothstep's weights have zero slope at the nodes.
#ifndef ODOLAB_SIM_VALUE_NOISE_H_
#define ODOLAB_SIM_VALUE_NOISE_H_

#include <array>
#include <cstdint>

#include "sim/lane_pair.h"

namespace odolab::sim {

// Returns the lattice value at node (i, j): uniform on [-sqrt(3), sqrt(3)) (mean 0, variance 1).
double LatticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j);

// Returns the noise at 't' in lattice units (a 1D field: the nodes (i, 0)).
double ValueNoise1(std::uint64_t seed, double t);

// Returns the noise at (x, y) in lattice units.
double ValueNoise2(std::uint64_t seed, double x, double y);

// The four node values of the last lattice square one caller sampled, so that a point that moves
// slowly (a wheel's contact, a few mm a step against a lattice of 20 cm or more) hashes them once
// per square, not per sample. One per sampled point; it belongs to one seed and one field (1D or
// 2D).
struct LatticeSquare {
  bool valid = false;
  std::int64_t i = 0, j = 0;
  double values[4] = {0.0, 0.0, 0.0, 0.0};  // (i, j), (i+1, j), (i, j+1), (i+1, j+1)
};

// Returns ValueNoise2(seed, x, y), bit for bit, reusing 'square''s node values where (x, y) lies
// in the same square (and refilling it otherwise).
double ValueNoise2(std::uint64_t seed, double x, double y, LatticeSquare& square);

// Returns ValueNoise1(seed, t), bit for bit, the same way: 'square' holds the nodes (i, 0) and
// (i + 1, 0) of the last interval (values[0] and values[1]).
double ValueNoise1(std::uint64_t seed, double t, LatticeSquare& square);

// Two points at once, one per lane (sim/lane_pair.h), each with its own square: lane k is
// ValueNoise2(seed, x[k], y[k], square_k), bit for bit, for one square root and one division.
Pair ValueNoise2Pair(std::uint64_t seed, Pair x, Pair y, LatticeSquare& square_0,
                     LatticeSquare& square_1);

// The same for ValueNoise1: lane k is ValueNoise1(seed_k, t[k], square_k), bit for bit.
Pair ValueNoise1Pair(const std::array<std::uint64_t, 2>& seeds, Pair t, LatticeSquare& square_0,
                     LatticeSquare& square_1);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_VALUE_NOISE_H_

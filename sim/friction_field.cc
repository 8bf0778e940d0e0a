#include "sim/friction_field.h"

#include <algorithm>
#include <cmath>

#include "sim/rng.h"

namespace odolab::sim {

FrictionField::FrictionField(const WorldSpec& world, std::uint64_t seed) : world_(world) {
  Rng rng(seed, "friction");
  trial_factor_ = 1.0 + world.mu_trial_stddev * rng.Normal();
  lattice_seed_ = rng.NextU64();
}

double FrictionField::LatticeValue(std::int64_t i, std::int64_t j) const {
  // A stateless hash of (seed, i, j) (splitmix64 finaliser) to a uniform value of variance 1.
  const std::uint64_t z = Mix64(lattice_seed_ ^ (static_cast<std::uint64_t>(i) * kGoldenGamma) ^
                                (static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4fULL));
  const double uniform = static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
  return std::sqrt(12.0) * (uniform - 0.5);
}

double FrictionField::MuAt(const Vec2& point) const {
  double mu = FrictionAt(world_, point) * trial_factor_;
  if (world_.mu_spatial_stddev > 0.0) {
    const double gx = point.x() / world_.mu_spatial_scale_m;
    const double gy = point.y() / world_.mu_spatial_scale_m;
    const double fx = std::floor(gx);
    const double fy = std::floor(gy);
    const double tx = gx - fx;
    const double ty = gy - fy;
    const auto i = static_cast<std::int64_t>(fx);
    const auto j = static_cast<std::int64_t>(fy);
    const double n = (1 - tx) * (1 - ty) * LatticeValue(i, j) +
                     tx * (1 - ty) * LatticeValue(i + 1, j) +
                     (1 - tx) * ty * LatticeValue(i, j + 1) + tx * ty * LatticeValue(i + 1, j + 1);
    mu *= 1.0 + world_.mu_spatial_stddev * n;
  }
  return std::max(mu, kMinMu);
}

}  // namespace odolab::sim

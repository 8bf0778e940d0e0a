#include "sim/friction_field.h"

#include <algorithm>

#include "sim/rng.h"
#include "sim/value_noise.h"

namespace odolab::sim {

FrictionField::FrictionField(const WorldSpec& world, std::uint64_t seed) : world_(world) {
  Rng rng(seed, "friction");
  trial_factor_ = 1.0 + world.mu_trial_stddev * rng.Normal();
  lattice_seed_ = rng.NextU64();
}

double FrictionField::Vary(double surface_mu, const Vec2& point, LatticeSquare* square) const {
  double mu = surface_mu * trial_factor_;
  if (world_.mu_spatial_stddev > 0.0) {
    const double x = point.x() / world_.mu_spatial_scale_m;
    const double y = point.y() / world_.mu_spatial_scale_m;
    LatticeSquare local;
    mu *= 1.0 + world_.mu_spatial_stddev *
                    ValueNoise2(lattice_seed_, x, y, square != nullptr ? *square : local);
  }
  return std::max(mu, kMinMu);
}

}  // namespace odolab::sim

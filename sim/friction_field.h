// FrictionField: the wheel-floor friction coefficient at any point of a world, for one run.
//
// mu(p) = surface_mu(p) * trial * (1 + spatial_stddev * n(p)), at least kMinMu, where trial =
// 1 + trial_stddev * N(0, 1) is drawn once per run and n is unit-variance smooth value noise
// (sim/value_noise.h) on a lattice of spacing spatial_scale, so the stated standard deviation is
// reached at every point. Both come from the run's seed ("friction" stream), so a run repeats
// exactly.
#ifndef ODOLAB_SIM_FRICTION_FIELD_H_
#define ODOLAB_SIM_FRICTION_FIELD_H_

#include <cstdint>

#include "sim/geometry.h"
#include "sim/value_noise.h"
#include "sim/world_spec.h"

namespace odolab::sim {

class FrictionField {
 public:
  // A coefficient never drops below this (a floor with no grip at all is not a floor).
  static constexpr double kMinMu = 1e-3;

  // 'world' must outlive the field.
  FrictionField(const WorldSpec& world, std::uint64_t seed);

  // Returns the friction coefficient at 'point' (world frame).
  double MuAt(const Vec2& point) const { return Vary(FrictionAt(world_, point), point); }

  // Returns the coefficient at 'point' of a surface whose nominal coefficient is 'surface_mu';
  // 'square' (optional, one per moving point) keeps the noise's last lattice square.
  double Vary(double surface_mu, const Vec2& point, LatticeSquare* square = nullptr) const;

  double trial_factor() const { return trial_factor_; }

 private:
  const WorldSpec& world_;
  std::uint64_t lattice_seed_ = 0;
  double trial_factor_ = 1.0;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_FRICTION_FIELD_H_

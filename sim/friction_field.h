// FrictionField: the wheel-floor friction coefficient at any point of a world, for one run.
//
// mu(p) = zone_mu(p) * trial * (1 + spatial_stddev * n(p)), at least kMinMu, where trial =
// 1 + trial_stddev * N(0, 1) is drawn once per run and n is smooth value noise: independent
// unit-variance values on a square lattice of spacing spatial_scale, interpolated bilinearly.
// Both come from the run's seed ("friction" stream), so a run repeats exactly.
#ifndef ODOLAB_SIM_FRICTION_FIELD_H_
#define ODOLAB_SIM_FRICTION_FIELD_H_

#include <cstdint>

#include "sim/geometry.h"
#include "sim/world_spec.h"

namespace odolab::sim {

class FrictionField {
 public:
  // A coefficient never drops below this (a floor with no grip at all is not a floor).
  static constexpr double kMinMu = 1e-3;

  // 'world' must outlive the field.
  FrictionField(const WorldSpec& world, std::uint64_t seed);

  // Returns the friction coefficient at 'point' (world frame).
  double MuAt(const Vec2& point) const;

  double trial_factor() const { return trial_factor_; }

 private:
  // Unit-variance value at lattice node (i, j), a pure function of the seed.
  double LatticeValue(std::int64_t i, std::int64_t j) const;

  const WorldSpec& world_;
  std::uint64_t lattice_seed_ = 0;
  double trial_factor_ = 1.0;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_FRICTION_FIELD_H_

// FloorProfile: the floor's height under a wheel, for one run: the cause of the non-systematic
// odometry error Borenstein & Feng name "travel over uneven floors" (a wheel that rolls over a
// bump turns further than it moves horizontally, and one wheel alone turns the robot).
//
// The height seen by the wheel's CENTRE (the envelope of the floor under a wheel of radius r),
// the sum of:
//   roughness   stddev * n(p / scale), n unit-variance smooth value noise (sim/value_noise.h)
//               seeded from the run ("floor" stream);
//   tile joints grooves along x = k s and y = k s (s the spacing) where the surface has joints,
//               each a cosine dip of the groove's width and depth min(depth, width^2 / (8 r))
//               (a wheel bridges a narrow groove and sinks only by the sagitta);
//   bumps       a raised cosine of height h across each segment, widened to w + 2 sqrt(2 r h) (the
//               wheel starts to climb before its contact point reaches the bump).
// The simulator turns the slope phi along the wheel's heading into the rim's horizontal speed
// r omega cos(phi) (sim/drive_dynamics.h).
#ifndef ODOLAB_SIM_FLOOR_PROFILE_H_
#define ODOLAB_SIM_FLOOR_PROFILE_H_

#include <array>
#include <cstdint>
#include <vector>

#include "sim/geometry.h"
#include "sim/value_noise.h"
#include "sim/world_spec.h"

namespace odolab::sim {

class FloorProfile {
 public:
  // 'world' must outlive the profile; 'wheel_radius_m' sets the envelope.
  FloorProfile(const WorldSpec& world, double wheel_radius_m, std::uint64_t seed);

  // Returns the height (m) at 'point'; 'joints' says whether the surface there has tile joints.
  double Height(const Vec2& point, bool joints) const;

  // Returns the slope dh/ds (dimensionless) at 'point' along the unit vector 'direction'.
  // 'squares' (optional, one pair per moving point) keep the roughness's last lattice squares.
  double Slope(const Vec2& point, const Vec2& direction, bool joints,
               std::array<LatticeSquare, 2>* squares = nullptr) const;

  // Whether the floor has any relief at all (a flat floor skips the evaluation).
  bool flat() const { return flat_; }

 private:
  // The joint grooves' and bumps' height and its gradient at 'point'.
  double Features(const Vec2& point, bool joints, Vec2* gradient) const;

  const WorldSpec& world_;
  std::uint64_t seed_ = 0;
  double joint_depth_m_ = 0.0;        // after the envelope
  std::vector<double> bump_width_m_;  // each bump's width after the envelope
  // Each bump's segment's box grown by half its width (and 1e-9 m against rounding): a point
  // outside it is farther than that from the segment, beyond the bump's profile.
  std::vector<Aabb> bump_reach_;
  bool flat_ = true;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_FLOOR_PROFILE_H_

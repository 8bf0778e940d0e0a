// Exact shortcuts for the world queries the simulator makes at every step around the robot: is a
// solid near the chassis (RayCaster::AnySolidNear), and which floor surface is under each contact
// (SurfaceAt). Both answers are constant over a disc the robot takes many steps to leave, so each
// is answered from the disc of an earlier query while the new query lies inside it, and queried
// afresh otherwise. The answers are the plain queries' own, not approximations: a test compares
// them along random walks. Nothing here reads a clock; each object belongs to one moving point.
#ifndef ODOLAB_SIM_CONTACT_QUERIES_H_
#define ODOLAB_SIM_CONTACT_QUERIES_H_

#include "sim/geometry.h"
#include "sim/ray_caster.h"
#include "sim/world_spec.h"

namespace odolab::sim {

// What the disc arguments below leave for rounding: the plain queries' distances are exact to
// about 1e-15 m in a world of some 100 m, so a point 1e-6 m inside a disc is inside it for them.
inline constexpr double kQueryDiscMarginM = 1e-6;

// RayCaster::AnySolidNear(center, radius) for a center that moves a little each call. When no
// solid comes within R of a point c (nor contains it), none comes within r of any point p with
// |p - c| + r <= R: a boundary within r of p would lie within R of c, and a solid containing p
// but not c would have a boundary on the segment between them. So one query with R = r + slack
// answers every call until the robot has moved 'slack'; near a solid, where that larger query
// says yes, the plain query is made (and the larger one retried only every kRetrySteps calls).
class SolidClearance {
 public:
  static constexpr double kSlackM = 0.25;
  static constexpr int kRetrySteps = 16;

  explicit SolidClearance(const RayCaster& caster) : caster_(&caster) {}

  // Returns caster.AnySolidNear(center, radius_m).
  bool AnySolidNear(const Vec2& center, double radius_m);

  // How many calls a clear disc answered (for tests).
  long long answered_from_disc() const { return answered_from_disc_; }

 private:
  const RayCaster* caster_;
  bool clear_ = false;  // whether the disc below is known clear
  Vec2 clear_center_{0.0, 0.0};
  double clear_radius_m_ = 0.0;
  int retry_in_ = 0;
  long long answered_from_disc_ = 0;
};

// SurfaceAt(world, point) for a point that moves a little each call (a wheel's or a caster's
// contact). SurfaceAt changes only where the point crosses a zone's edge; the answer at a point
// holds over the disc out to its nearest edge (of any zone), so a call inside that disc returns
// the cached surface.
class SurfaceLookup {
 public:
  // 'world' must outlive the lookup.
  explicit SurfaceLookup(const WorldSpec& world) : world_(&world) {}

  // Returns SurfaceAt(world, point). (Inline where the disc answers, as it does on almost every
  // step.)
  Surface At(const Vec2& point) {
    if ((point - center_).squaredNorm() < inside_squared_) {
      ++answered_from_disc_;
      return surface_;
    }
    return Recompute(point);
  }

  long long answered_from_disc() const { return answered_from_disc_; }

 private:
  // SurfaceAt(world, point), and the disc around 'point' it holds over.
  Surface Recompute(const Vec2& point);

  const WorldSpec* world_;
  Vec2 center_{0.0, 0.0};
  // The square of the distance from center_ to the nearest zone edge less the margin (negative:
  // no disc yet, or one too small to use), compared with squared distances.
  double inside_squared_ = -1.0;
  Surface surface_;
  long long answered_from_disc_ = 0;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_CONTACT_QUERIES_H_

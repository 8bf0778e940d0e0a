#include "sim/contact_queries.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odolab::sim {

bool SolidClearance::AnySolidNear(const Vec2& center, double radius_m) {
  if (clear_ && (center - clear_center_).norm() + radius_m <= clear_radius_m_ - kQueryDiscMarginM) {
    ++answered_from_disc_;
    return false;
  }
  clear_ = false;
  if (retry_in_ > 0) {
    --retry_in_;
    return caster_->AnySolidNear(center, radius_m);
  }
  const double larger = radius_m + kSlackM;
  if (!caster_->AnySolidNear(center, larger)) {
    clear_ = true;
    clear_center_ = center;
    clear_radius_m_ = larger;
    return false;
  }
  retry_in_ = kRetrySteps;
  return caster_->AnySolidNear(center, radius_m);
}

Surface SurfaceLookup::Recompute(const Vec2& point) {
  surface_ = SurfaceAt(*world_, point);
  double nearest_squared = std::numeric_limits<double>::infinity();
  for (const FrictionZone& zone : world_->surfaces) {
    const Polygon& polygon = zone.polygon;
    for (std::size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
      nearest_squared =
          std::min(nearest_squared, PointSegmentDistanceSquared(point, polygon[j], polygon[i]));
    }
  }
  center_ = point;
  const double inside = std::sqrt(nearest_squared) - kQueryDiscMarginM;
  inside_squared_ = inside > 0.0 ? inside * inside : -1.0;
  return surface_;
}

}  // namespace odolab::sim

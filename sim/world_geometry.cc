#include "sim/world_geometry.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace odolab::sim {
namespace {

// Margin around the geometry when the world file gives no bounds: enough for a robot to stand
// just outside the outermost obstacle.
constexpr double kBoundsMarginM = 0.5;
// Extent of a world with no geometry and no bounds, around the spawn.
constexpr double kEmptyWorldHalfExtentM = 5.0;

void AddCcw(Polygon polygon, std::vector<Polygon>& out) {
  if (SignedArea(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  out.push_back(std::move(polygon));
}

// One wall segment as a rectangle, extended by half the thickness past both ends.
Polygon WallSegment(const Vec2& a, const Vec2& b, double thickness_m) {
  const Vec2 along = (b - a).normalized();
  const double length = (b - a).norm() + thickness_m;
  const Vec2 center = 0.5 * (a + b);
  return BoxCorners(center, length, thickness_m, std::atan2(along.y(), along.x()));
}

}  // namespace

WorldGeometry BuildWorldGeometry(const WorldSpec& world) {
  WorldGeometry geometry;
  for (const Obstacle& obstacle : world.obstacles) {
    std::visit(
        [&](const auto& shape) {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<T, CircleObstacle>) {
            geometry.discs.push_back({shape.center, shape.radius_m});
          } else if constexpr (std::is_same_v<T, BoxObstacle>) {
            AddCcw(BoxCorners(shape.center, shape.size_m.x(), shape.size_m.y(), shape.yaw_rad),
                   geometry.polygons);
          } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
            AddCcw(shape.points, geometry.polygons);
          } else if constexpr (std::is_same_v<T, WallObstacle>) {
            const std::size_t n = shape.points.size();
            const std::size_t segments = shape.closed ? n : n - 1;
            for (std::size_t i = 0; i < segments; ++i) {
              AddCcw(WallSegment(shape.points[i], shape.points[(i + 1) % n], shape.thickness_m),
                     geometry.polygons);
            }
          } else if constexpr (std::is_same_v<T, MapImageObstacle>) {
            for (const Aabb& rect : shape.rects) {
              AddCcw(
                  {rect.min, {rect.max.x(), rect.min.y()}, rect.max, {rect.min.x(), rect.max.y()}},
                  geometry.polygons);
            }
          }
        },
        obstacle.shape);
  }

  if (world.bounds) {
    geometry.bounds = *world.bounds;
  } else {
    Aabb bounds;
    for (const Polygon& polygon : geometry.polygons) bounds.Extend(BoundsOf(polygon));
    for (const Disc& disc : geometry.discs) bounds.Extend(disc.bounds());
    const Vec2 spawn(world.spawn.x_m, world.spawn.y_m);
    if (bounds.empty()) {
      bounds.Extend(spawn - Vec2::Constant(kEmptyWorldHalfExtentM));
      bounds.Extend(spawn + Vec2::Constant(kEmptyWorldHalfExtentM));
    } else {
      bounds.Extend(spawn);
      bounds.min -= Vec2::Constant(kBoundsMarginM);
      bounds.max += Vec2::Constant(kBoundsMarginM);
    }
    geometry.bounds = bounds;
  }
  return geometry;
}

bool IsInsideSolid(const WorldGeometry& geometry, const Vec2& point) {
  for (const Disc& disc : geometry.discs) {
    if ((point - disc.center).squaredNorm() < disc.radius_m * disc.radius_m) return true;
  }
  for (const Polygon& polygon : geometry.polygons) {
    if (PointInPolygon(point, polygon)) return true;
  }
  return false;
}

}  // namespace odolab::sim

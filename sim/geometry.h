// Plane geometry as pure functions: polygons, segments, rays and circles in world metres.
#ifndef ODOLAB_SIM_GEOMETRY_H_
#define ODOLAB_SIM_GEOMETRY_H_

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace odolab::sim {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// An axis-aligned rectangle [min, max].
struct Aabb {
  Vec2 min{kInfinity, kInfinity};
  Vec2 max{-kInfinity, -kInfinity};

  bool empty() const { return min.x() > max.x() || min.y() > max.y(); }
  void Extend(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Extend(const Aabb& other) {
    if (other.empty()) return;
    Extend(other.min);
    Extend(other.max);
  }
  bool Contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};

// Returns the z component of the cross product a x b.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Returns the signed area of a closed polygon: positive when counter-clockwise.
double SignedArea(const Polygon& polygon);

// Returns the bounding box of the points.
Aabb BoundsOf(const Polygon& points);

// Returns true if the closed segments [a0, a1] and [b0, b1] share at least one point.
bool SegmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

// Returns the first pair of edges (i, j), edge i running from vertex i to vertex i+1, that touch
// although they are not neighbours, or that overlap as neighbours; nullopt for a simple polygon.
std::optional<std::pair<int, int>> FindSelfIntersection(const Polygon& polygon);

// Returns true if 'p' lies strictly inside the closed polygon (even-odd rule).
bool PointInPolygon(const Vec2& p, const Polygon& polygon);

// Returns the distance t >= 0 along the unit direction 'dir' from 'origin' at which the ray meets
// the segment [a, b], or +inf if it misses.
double RaySegmentDistance(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b);

// Returns the distance t >= 0 along the unit direction 'dir' at which a ray from 'origin' outside
// the circle enters it, or +inf if it misses. From inside, returns the distance to the exit.
double RayCircleDistance(const Vec2& origin, const Vec2& dir, const Vec2& center, double radius);

// Returns the squared distance from 'p' to the segment [a, b].
double PointSegmentDistanceSquared(const Vec2& p, const Vec2& a, const Vec2& b);

// Returns true if the closed segment [a, b] meets the closed box [lo, hi].
bool SegmentTouchesBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);

// Returns true if the closed disc meets the closed box [lo, hi].
bool CircleTouchesBox(const Vec2& center, double radius, const Vec2& lo, const Vec2& hi);

// Returns (cos(a + d), sin(a + d)) from 'heading' = (cos a, sin a), for a small turn |d| <=
// kSmallTurnRad: the rotation by d with its cosine and sine from their Taylor series to the
// tenth power (the next term is under 3e-20), so no libm call; within a few ulps of the exact.
inline constexpr double kSmallTurnRad = 0.05;
// The series themselves, for a double or for each lane of a sim/lane_pair.h Pair.
template <typename T>
inline void SmallTurnCosSin(T d, T& cos_d, T& sin_d) {
  const T d2 = d * d;
  cos_d = 1.0 - d2 * (1.0 / 2 - d2 * (1.0 / 24 - d2 * (1.0 / 720 - d2 * (1.0 / 40320))));
  sin_d = d * (1.0 - d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040 - d2 * (1.0 / 362880)))));
}
inline Vec2 TurnBySmallAngle(const Vec2& heading, double d) {
  double cos_d, sin_d;
  SmallTurnCosSin(d, cos_d, sin_d);
  return {heading.x() * cos_d - heading.y() * sin_d, heading.y() * cos_d + heading.x() * sin_d};
}

// Returns the corners (counter-clockwise) of a w x h box centred on 'center' and turned by 'yaw'.
Polygon BoxCorners(const Vec2& center, double width, double height, double yaw_rad);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_GEOMETRY_H_

#include "sim/geometry.h"

#include <algorithm>
#include <cmath>

#include "mapper/base/pose2.h"

namespace odolab::sim {
namespace {

// Returns the orientation of the triple (a, b, c): +1 CCW, -1 CW, 0 collinear.
int Orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double value = Cross(b - a, c - a);
  return (value > 0.0) - (value < 0.0);
}

// Returns true if 'p', known collinear with [a, b], lies within its bounding box.
bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
         p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
}

}  // namespace

double SignedArea(const Polygon& polygon) {
  double twice_area = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    twice_area += Cross(polygon[i], polygon[(i + 1) % n]);
  }
  return 0.5 * twice_area;
}

Aabb BoundsOf(const Polygon& points) {
  Aabb box;
  for (const Vec2& p : points) box.Extend(p);
  return box;
}

// The classic orientation test (Cormen et al., "Introduction to Algorithms", 33.1).
bool SegmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const int o1 = Orientation(a0, a1, b0);
  const int o2 = Orientation(a0, a1, b1);
  const int o3 = Orientation(b0, b1, a0);
  const int o4 = Orientation(b0, b1, a1);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && OnSegment(a0, a1, b0)) return true;
  if (o2 == 0 && OnSegment(a0, a1, b1)) return true;
  if (o3 == 0 && OnSegment(b0, b1, a0)) return true;
  if (o4 == 0 && OnSegment(b0, b1, a1)) return true;
  return false;
}

std::optional<std::pair<int, int>> FindSelfIntersection(const Polygon& polygon) {
  const int n = static_cast<int>(polygon.size());
  for (int i = 0; i < n; ++i) {
    const Vec2& a0 = polygon[i];
    const Vec2& a1 = polygon[(i + 1) % n];
    if (a0 == a1) return std::make_pair(i, i);  // a zero-length edge (repeated vertex)
    for (int j = i + 1; j < n; ++j) {
      const Vec2& b0 = polygon[j];
      const Vec2& b1 = polygon[(j + 1) % n];
      const bool neighbours = (j == i + 1) || (i == 0 && j == n - 1);
      if (neighbours) {
        // Neighbours share one vertex; they are bad only if they fold back over each other.
        const Vec2& shared = (j == i + 1) ? a1 : a0;
        const Vec2& other_a = (j == i + 1) ? a0 : a1;
        const Vec2& other_b = (j == i + 1) ? b1 : b0;
        if (Orientation(other_a, shared, other_b) == 0 &&
            (other_a - shared).dot(other_b - shared) > 0.0) {
          return std::make_pair(i, j);
        }
        continue;
      }
      if (SegmentsIntersect(a0, a1, b0, b1)) return std::make_pair(i, j);
    }
  }
  return std::nullopt;
}

bool PointInPolygon(const Vec2& p, const Polygon& polygon) {
  bool inside = false;
  for (std::size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

double RaySegmentDistance(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b) {
  // Solve origin + t dir = a + u (b - a) for t >= 0, u in [0, 1].
  const Vec2 edge = b - a;
  const double denom = Cross(dir, edge);
  if (denom == 0.0) return kInfinity;  // parallel: a grazing ray does not count as a hit
  const Vec2 to_a = a - origin;
  const double t = Cross(to_a, edge) / denom;
  const double u = Cross(to_a, dir) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return kInfinity;
  return t;
}

double RayCircleDistance(const Vec2& origin, const Vec2& dir, const Vec2& center, double radius) {
  const Vec2 to_origin = origin - center;
  const double b = to_origin.dot(dir);
  const double c = to_origin.squaredNorm() - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return kInfinity;
  const double root = std::sqrt(discriminant);
  if (c > 0.0) {  // outside: the nearer root, if ahead
    const double t = -b - root;
    return t >= 0.0 ? t : kInfinity;
  }
  return -b + root;  // inside or on the circle: the exit
}

double PointSegmentDistanceSquared(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double length_squared = edge.squaredNorm();
  const double u =
      length_squared > 0.0 ? std::clamp((p - a).dot(edge) / length_squared, 0.0, 1.0) : 0.0;
  return (a + u * edge - p).squaredNorm();
}

// A separating-axis test: the box's axes (its bounding-box overlap), then the segment's normal.
bool SegmentTouchesBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  if (std::max(a.x(), b.x()) < lo.x() || std::min(a.x(), b.x()) > hi.x() ||
      std::max(a.y(), b.y()) < lo.y() || std::min(a.y(), b.y()) > hi.y()) {
    return false;
  }
  const Vec2 edge = b - a;
  int positive = 0;
  int negative = 0;
  for (const Vec2& corner : {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())}) {
    const double side = Cross(edge, corner - a);
    positive += side >= 0.0;
    negative += side <= 0.0;
  }
  return positive > 0 && negative > 0;
}

bool CircleTouchesBox(const Vec2& center, double radius, const Vec2& lo, const Vec2& hi) {
  const Vec2 nearest = center.cwiseMax(lo).cwiseMin(hi);
  return (nearest - center).squaredNorm() <= radius * radius;
}

Polygon BoxCorners(const Vec2& center, double width, double height, double yaw_rad) {
  const base::Pose2 box{center.x(), center.y(), yaw_rad};
  const double hw = 0.5 * width;
  const double hh = 0.5 * height;
  Polygon corners;
  for (const Vec2& local : {Vec2(-hw, -hh), Vec2(hw, -hh), Vec2(hw, hh), Vec2(-hw, hh)}) {
    corners.push_back(box.Apply(local));
  }
  return corners;
}

}  // namespace odolab::sim

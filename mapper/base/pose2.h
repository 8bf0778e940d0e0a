// Pose2: the one 2D rigid transform of odolab (a pose is the transform from its own frame to its
// parent's), on Eigen vectors: compose, inverse, apply to a point or a direction, interpolate.
// Laid out as geometry_msgs/Pose2D (REP-103: x forward, y left, yaw counter-clockwise).
//
// Every rotation of a point by a heading goes through here, so all of them round alike: Apply
// computes (x + c px - s py, y + s px + c py) in exactly that order.
#ifndef ODOLAB_MAPPER_BASE_POSE2_H_
#define ODOLAB_MAPPER_BASE_POSE2_H_

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace odolab::base {

// Returns 'angle_rad' wrapped to (-pi, pi].
inline double WrapAngle(double angle_rad) {
  // Already in range (nearly every call: a heading stepped by a few milliradians), remainder()
  // would return it unchanged; it is a libm call that took 5 % of a simulated run.
  if (angle_rad > -std::numbers::pi && angle_rad <= std::numbers::pi) return angle_rad;
  double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Eigen::Vector2d translation() const { return {x_m, y_m}; }

  // Returns the direction 'v' (this frame) turned into the parent frame: R v.
  Eigen::Vector2d Rotate(const Eigen::Vector2d& v) const {
    return RotateBy(v, std::cos(yaw_rad), std::sin(yaw_rad));
  }
  // Returns the point 'p' (this frame) in the parent frame: R p + t.
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const {
    return Apply(p, std::cos(yaw_rad), std::sin(yaw_rad));
  }
  // Rotate and Apply with the heading's cosine 'c' and sine 's' already taken (cos and sin of
  // yaw_rad), for a caller that uses one heading many times.
  static Eigen::Vector2d RotateBy(const Eigen::Vector2d& v, double c, double s) {
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
  }
  Eigen::Vector2d Apply(const Eigen::Vector2d& p, double c, double s) const {
    return {x_m + c * p.x() - s * p.y(), y_m + s * p.x() + c * p.y()};
  }
  // Returns the point 'p' (parent frame) in this frame: R^T (p - t).
  Eigen::Vector2d ToLocal(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw_rad);
    const double s = std::sin(yaw_rad);
    const double dx = p.x() - x_m;
    const double dy = p.y() - y_m;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  // Returns this * other: 'other' is expressed in this pose's frame. The heading is wrapped.
  Pose2 Compose(const Pose2& other) const {
    const Eigen::Vector2d p = Apply(other.translation());
    return {p.x(), p.y(), WrapAngle(yaw_rad + other.yaw_rad)};
  }
  // Returns the inverse transform: Compose(Inverse()) is the identity.
  Pose2 Inverse() const {
    const Eigen::Vector2d p = ToLocal({0.0, 0.0});
    return {p.x(), p.y(), WrapAngle(-yaw_rad)};
  }
  bool operator==(const Pose2&) const = default;
};

// Returns the pose a fraction 'f' of the way from 'a' to 'b' (f in [0, 1]): the position on the
// straight line, the heading turned the short way round, a.yaw + f wrap(b.yaw - a.yaw). With
// 'wrap' false the heading is left continuous (it may leave (-pi, pi]), as a step's own
// interpolation keeps it.
inline Pose2 Interpolate(const Pose2& a, const Pose2& b, double f, bool wrap = true) {
  const double yaw = a.yaw_rad + f * WrapAngle(b.yaw_rad - a.yaw_rad);
  return {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), wrap ? WrapAngle(yaw) : yaw};
}

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_POSE2_H_

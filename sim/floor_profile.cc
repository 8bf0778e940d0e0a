#include "sim/floor_profile.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/rng.h"
#include "sim/value_noise.h"

namespace odolab::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A cosine profile of 'height' over 'width' centred at u = 0: its value and slope d/du.
void Cosine(double u, double width, double height, double* value, double* slope) {
  if (std::abs(u) >= 0.5 * width) return;
  const double phase = 2.0 * kPi * u / width;
  *value += 0.5 * height * (1.0 + std::cos(phase));
  *slope += -0.5 * height * std::sin(phase) * 2.0 * kPi / width;
}

}  // namespace

FloorProfile::FloorProfile(const WorldSpec& world, double wheel_radius_m, std::uint64_t seed)
    : world_(world) {
  Rng rng(seed, "floor");
  seed_ = rng.NextU64();
  const FloorRelief& relief = world.relief;
  joint_depth_m_ = std::min(relief.joint_depth_m,
                            relief.joint_width_m * relief.joint_width_m / (8.0 * wheel_radius_m));
  for (const FloorBump& bump : relief.bumps) {
    const double width = bump.width_m + 2.0 * std::sqrt(2.0 * wheel_radius_m * bump.height_m);
    bump_width_m_.push_back(width);
    const Vec2 grow = Vec2::Constant(0.5 * width * (1.0 + 1e-9) + 1e-9);
    Aabb reach;
    reach.Extend(bump.a.cwiseMin(bump.b) - grow);
    reach.Extend(bump.a.cwiseMax(bump.b) + grow);
    bump_reach_.push_back(reach);
  }
  flat_ = relief.roughness_stddev_m == 0.0 &&
          (relief.joint_spacing_m == 0.0 || joint_depth_m_ == 0.0) && relief.bumps.empty();
}

double FloorProfile::Features(const Vec2& point, bool joints, Vec2* gradient) const {
  const FloorRelief& relief = world_.relief;
  double height = 0.0;
  // The gradient's two components as scalars, stored once as a whole vector at the end (the
  // caller reads it as one: see sim/lane_pair.h on store-to-load forwarding).
  double grad_x = 0.0, grad_y = 0.0;
  if (joints && relief.joint_spacing_m > 0.0 && joint_depth_m_ > 0.0) {
    // The joints across x, then those across y: each its height and its slope along the axis.
    const auto joint = [&](double c, double& grad) {
      const double u = c - relief.joint_spacing_m * std::round(c / relief.joint_spacing_m);
      double value = 0.0, slope = 0.0;
      Cosine(u, relief.joint_width_m, -joint_depth_m_, &value, &slope);
      height += value;
      grad += slope;
    };
    joint(point.x(), grad_x);
    joint(point.y(), grad_y);
  }
  for (std::size_t b = 0; b < relief.bumps.size(); ++b) {
    const FloorBump& bump = relief.bumps[b];
    if (bump.height_m == 0.0 || !bump_reach_[b].Contains(point)) continue;
    const double width = bump_width_m_[b];
    // The distance to the segment and its gradient (the unit vector away from the closest point).
    const Vec2 ab = bump.b - bump.a;
    const double f = std::clamp((point - bump.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Vec2 away = point - (bump.a + f * ab);
    const double u = away.norm();
    if (u >= 0.5 * width) continue;
    double value = 0.0, slope = 0.0;
    Cosine(u, width, bump.height_m, &value, &slope);
    height += value;
    if (u > 0.0) {
      grad_x += slope * away.x() / u;
      grad_y += slope * away.y() / u;
    }
  }
  if (gradient != nullptr) *gradient = Vec2(grad_x, grad_y);
  return height;
}

double FloorProfile::Height(const Vec2& point, bool joints) const {
  double height = Features(point, joints, nullptr);
  const FloorRelief& relief = world_.relief;
  if (relief.roughness_stddev_m > 0.0) {
    height += relief.roughness_stddev_m * ValueNoise2(seed_, point.x() / relief.roughness_scale_m,
                                                      point.y() / relief.roughness_scale_m);
  }
  return height;
}

double FloorProfile::Slope(const Vec2& point, const Vec2& direction, bool joints,
                           std::array<LatticeSquare, 2>* squares) const {
  if (flat_) return 0.0;
  Vec2 gradient;
  Features(point, joints, &gradient);
  double slope = gradient.dot(direction);
  const FloorRelief& relief = world_.relief;
  if (relief.roughness_stddev_m > 0.0) {
    // The roughness by a central difference over a small fraction of its correlation length.
    const double h = 1e-3 * relief.roughness_scale_m;
    const Vec2 ahead = (point + h * direction) / relief.roughness_scale_m;
    const Vec2 behind = (point - h * direction) / relief.roughness_scale_m;
    // The two samples side by side (ValueNoise2 in each lane, the same bits), from the caller's
    // squares, else from fresh ones (made only then: zeroing them was a tenth of the call).
    const auto noise_at = [&](std::array<LatticeSquare, 2>& s) {
      return ValueNoise2Pair(seed_, Pair{ahead.x(), behind.x()}, Pair{ahead.y(), behind.y()}, s[0],
                             s[1]);
    };
    Pair noise;
    if (squares != nullptr) {
      noise = noise_at(*squares);
    } else {
      std::array<LatticeSquare, 2> local;
      noise = noise_at(local);
    }
    slope += relief.roughness_stddev_m * (noise[0] - noise[1]) / (2.0 * h);
  }
  return slope;
}

}  // namespace odolab::sim

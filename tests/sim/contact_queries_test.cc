// Tests for sim/contact_queries.h and the lattice square of sim/value_noise.h: each shortcut
// against the plain query it stands for, call by call, along random walks that cross what
// changes the answer (walls, zone edges, lattice lines).
#include "sim/contact_queries.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "sim/rng.h"
#include "sim/value_noise.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// A point that moves as a wheel's contact does (up to 5 mm a call), turning at random, with now
// and then a jump (a new trial's start) to a uniform point of 'box'.
class Walker {
 public:
  Walker(const Aabb& box, std::uint64_t seed) : box_(box), rng_(seed, "walker") { Jump(); }
  const Vec2& Next() {
    if (rng_.Uniform(0.0, 1.0) < 1e-3) {
      Jump();
    } else {
      heading_ += rng_.Uniform(-0.2, 0.2);
      p_ += rng_.Uniform(0.0, 0.005) * Vec2(std::cos(heading_), std::sin(heading_));
      if (!box_.Contains(p_)) Jump();
    }
    return p_;
  }

 private:
  void Jump() {
    p_ = {rng_.Uniform(box_.min.x(), box_.max.x()), rng_.Uniform(box_.min.y(), box_.max.y())};
    heading_ = rng_.Uniform(-M_PI, M_PI);
  }
  Aabb box_;
  Rng rng_;
  Vec2 p_{0.0, 0.0};
  double heading_ = 0.0;
};

TEST(SolidClearanceTest, AnswersAsThePlainQueryAlongWalksPastWalls) {
  // The share of clear calls a disc answers: in the open hall nearly all; among turtlebot3_world's
  // pillars (a 0.25 m slack against gaps of about a metre) about half.
  const std::pair<const char*, double> worlds[] = {
      {"turtlebot3_world", 0.3}, {"calibration_hall", 0.95}, {"office_corridors", 0.5}};
  for (const auto& [name, share] : worlds) {
    const WorldSpec world = LoadWorldSpec(testing::ShippedWorld(name));
    const WorldGeometry geometry = BuildWorldGeometry(world);
    const RayCaster caster(geometry);
    SolidClearance clearance(caster);
    Walker walker(geometry.bounds, 7);
    Rng rng(3, "radius");
    int near = 0;
    const int calls = 200000;
    for (int i = 0; i < calls; ++i) {
      const Vec2 p = walker.Next();
      const double radius = rng.Uniform(0.15, 0.3);  // a footprint's reach, its speed varying
      const bool plain = caster.AnySolidNear(p, radius);
      ASSERT_EQ(clearance.AnySolidNear(p, radius), plain)
          << name << " call " << i << " at (" << p.x() << ", " << p.y() << ") r " << radius;
      near += plain;
    }
    // Both answers occur, and most calls were answered from a clear disc.
    EXPECT_GT(near, 100) << name;
    EXPECT_LT(near, calls - 1000) << name;
    EXPECT_GT(clearance.answered_from_disc(), share * (calls - near)) << name;
    std::printf("%s: %d near, %lld of %d clear calls from a disc\n", name, near,
                clearance.answered_from_disc(), calls - near);
  }
}

TEST(SurfaceLookupTest, AnswersAsSurfaceAtAlongWalksAcrossZoneEdges) {
  const WorldSpec world = LoadWorldSpec(testing::ShippedWorld("calibration_hall"));
  ASSERT_GE(world.surfaces.size(), 3u);
  // Walks within the zones' band (x in [-13, 13], y in [-11, 15]), across their edges.
  Aabb box;
  box.Extend({-13.0, -11.0});
  box.Extend({13.0, 15.0});
  SurfaceLookup lookup(world);
  Walker walker(box, 11);
  int changes = 0;
  Surface last;
  const int calls = 400000;
  for (int i = 0; i < calls; ++i) {
    const Vec2 p = walker.Next();
    const Surface plain = SurfaceAt(world, p);
    const Surface cached = lookup.At(p);
    ASSERT_EQ(cached.mu, plain.mu) << "call " << i << " at (" << p.x() << ", " << p.y() << ")";
    ASSERT_EQ(cached.rolling_resistance, plain.rolling_resistance) << "call " << i;
    ASSERT_EQ(cached.tile_joints, plain.tile_joints) << "call " << i;
    changes += i > 0 && plain.mu != last.mu;
    last = plain;
  }
  EXPECT_GT(changes, 20);  // the walks crossed zone edges (not only by jumps)
  EXPECT_GT(lookup.answered_from_disc(), calls * 9 / 10);
}

TEST(LatticeSquareTest, CachedNoiseEqualsThePlainNoiseBitForBit) {
  Aabb box;
  box.Extend({-3.0, -3.0});
  box.Extend({3.0, 3.0});
  Walker walker(box, 5);
  LatticeSquare square;
  const std::uint64_t seed = 0x5eed;
  int refills = 0;
  std::int64_t last_i = 0, last_j = 0;
  for (int i = 0; i < 100000; ++i) {
    const Vec2 p = walker.Next() / 0.2;  // a 20 cm lattice, as the floor's roughness
    const double plain = ValueNoise2(seed, p.x(), p.y());
    const double cached = ValueNoise2(seed, p.x(), p.y(), square);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(cached), std::bit_cast<std::uint64_t>(plain))
        << "sample " << i;
    refills += i == 0 || square.i != last_i || square.j != last_j;
    last_i = square.i;
    last_j = square.j;
  }
  EXPECT_GT(refills, 100);          // the walk crossed lattice lines
  EXPECT_LT(refills, 100000 / 10);  // and stayed in a square for many samples
}

}  // namespace
}  // namespace odolab::sim

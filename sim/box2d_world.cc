#include "sim/box2d_world.h"

#include <box2d/box2d.h>

#include <vector>

namespace odolab::sim {
namespace {

// Box2D asserts that chain vertices are further apart than b2_linearSlop (5 mm); closer ones
// are merged. Solids that thin cannot be represented by Box2D anyway (the house's 1 cm shelf
// backs are the thinnest shipped).
constexpr float kMinChainEdgeM = b2_linearSlop;

class ClosestHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture*, const b2Vec2&, const b2Vec2&, float fraction) override {
    closest = std::min(closest, fraction);
    return fraction;  // clip the ray to this hit and keep looking for nearer ones
  }
  float closest = 1.0f;
};

}  // namespace

struct Box2dWorld::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};  // top-down: no gravity in the plane
  int fixtures = 0;
};

Box2dWorld::Box2dWorld(const WorldGeometry& geometry) : impl_(std::make_unique<Impl>()) {
  b2BodyDef body_def;
  body_def.type = b2_staticBody;
  b2Body* ground = impl_->world.CreateBody(&body_def);
  for (const Polygon& polygon : geometry.polygons) {
    std::vector<b2Vec2> vertices;
    for (const Vec2& p : polygon) {
      const b2Vec2 v(static_cast<float>(p.x()), static_cast<float>(p.y()));
      if (!vertices.empty() && b2Distance(vertices.back(), v) <= kMinChainEdgeM) continue;
      vertices.push_back(v);
    }
    while (vertices.size() > 1 && b2Distance(vertices.back(), vertices.front()) <= kMinChainEdgeM) {
      vertices.pop_back();
    }
    if (vertices.size() < 3) continue;
    b2ChainShape chain;
    chain.CreateLoop(vertices.data(), static_cast<int32>(vertices.size()));
    ground->CreateFixture(&chain, 0.0f);
    ++impl_->fixtures;
  }
  for (const Disc& disc : geometry.discs) {
    b2CircleShape circle;
    circle.m_p.Set(static_cast<float>(disc.center.x()), static_cast<float>(disc.center.y()));
    circle.m_radius = static_cast<float>(disc.radius_m);
    ground->CreateFixture(&circle, 0.0f);
    ++impl_->fixtures;
  }
}

Box2dWorld::~Box2dWorld() = default;

double Box2dWorld::RayCast(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  const b2Vec2 p1(static_cast<float>(origin.x()), static_cast<float>(origin.y()));
  const b2Vec2 p2(static_cast<float>(origin.x() + dir.x() * max_range_m),
                  static_cast<float>(origin.y() + dir.y() * max_range_m));
  ClosestHit callback;
  impl_->world.RayCast(&callback, p1, p2);
  return callback.closest < 1.0f ? callback.closest * max_range_m : kInfinity;
}

int Box2dWorld::static_fixture_count() const { return impl_->fixtures; }

}  // namespace odolab::sim

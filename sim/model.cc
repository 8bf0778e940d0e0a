#include "sim/model.h"

#include <algorithm>
#include <stdexcept>

namespace odolab::sim {

std::shared_ptr<const Model> CompileModel(const WorldSpec& world, const RobotSpec& robot,
                                          double gravity_mps2) {
  if (robot.footprint.size() > 8) {
    throw std::invalid_argument("the footprint may have at most 8 points (Box2D polygons)");
  }
  auto model = std::make_shared<Model>();
  model->world = world;
  model->robot = robot;
  model->geometry = BuildWorldGeometry(model->world);
  // The LiDAR's beams are cast one by one at its range: index the cells' directions for it.
  model->ray_caster = std::make_unique<RayCaster>(model->geometry, RayCaster::kDefaultCellSizeM,
                                                  model->robot.lidar.range_max);
  model->drive = MakeDriveModel(model->robot, gravity_mps2);
  for (const Vec2& p : model->robot.footprint) {
    model->footprint_radius_m = std::max(model->footprint_radius_m, p.norm());
  }
  return model;
}

}  // namespace odolab::sim

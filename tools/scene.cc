#include "tools/scene.h"

#include "tools/resolve.h"

namespace odolab::tools {

Scene LoadScene(const std::string& world_name, const std::string& robot_name) {
  Scene scene;
  scene.world = sim::LoadWorldSpec(ResolveWorld(world_name));
  scene.robot = sim::LoadRobotSpec(ResolveRobot(robot_name));
  scene.geometry = sim::BuildWorldGeometry(scene.world);
  scene.caster = std::make_unique<sim::RayCaster>(scene.geometry);
  return scene;
}

}  // namespace odolab::tools

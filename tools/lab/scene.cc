#include "tools/lab/scene.h"

namespace odolab::tools {

Scene LoadScene(const std::string& world_name, const std::string& robot_name,
                const std::vector<Override>& overrides) {
  Scene scene;
  RunSetup setup = LoadRunSetup(world_name, robot_name, overrides, 1);
  scene.world = std::move(setup.world);
  scene.robot = std::move(setup.robot);
  scene.geometry = sim::BuildWorldGeometry(scene.world);
  scene.caster = std::make_unique<sim::RayCaster>(scene.geometry);
  return scene;
}

}  // namespace odolab::tools

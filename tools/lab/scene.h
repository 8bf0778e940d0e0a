// Scene: a world and a robot loaded together with the structures built from them, as the CLI
// commands and the demo use them.
#ifndef ODOLAB_TOOLS_LAB_SCENE_H_
#define ODOLAB_TOOLS_LAB_SCENE_H_

#include <memory>
#include <string>

#include "sim/ray_caster.h"
#include "sim/robot_spec.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

struct Scene {
  sim::WorldSpec world;
  sim::RobotSpec robot;
  sim::WorldGeometry geometry;
  std::unique_ptr<sim::RayCaster> caster;
};

// Loads the world and robot named (or pathed) 'world_name' and 'robot_name'. Throws
// base::InputError on bad input.
Scene LoadScene(const std::string& world_name, const std::string& robot_name,
                const std::vector<Override>& overrides = {});

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_SCENE_H_

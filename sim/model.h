// Model: everything about a run that never changes, compiled once from the specs (the role of
// MuJoCo's mjModel): the world and robot as loaded, the world's geometry, the ray caster's index
// and the drive model. A Simulator holds the changing state (mjData) and only reads its Model,
// so any number of Simulators, on any number of threads, can share one: a sweep's or an
// experiment's trials compile the model once.
#ifndef ODOLAB_SIM_MODEL_H_
#define ODOLAB_SIM_MODEL_H_

#include <memory>

#include "sim/drive_dynamics.h"
#include "sim/ray_caster.h"
#include "sim/robot_spec.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"

namespace odolab::sim {

struct Model {
  WorldSpec world;
  RobotSpec robot;
  WorldGeometry geometry;                 // the world's solids, checked and merged
  std::unique_ptr<RayCaster> ray_caster;  // the LiDAR's (and the contact test's) index
  DriveModel drive;                       // the robot's wheels, casters and servos
  double footprint_radius_m = 0.0;        // of the circle about base_link around the footprint
};

// Compiles 'world' and 'robot' under gravity 'gravity_mps2'. Throws std::invalid_argument if the
// robot cannot be simulated (see MakeDriveModel; a footprint of more than 8 points).
std::shared_ptr<const Model> CompileModel(const WorldSpec& world, const RobotSpec& robot,
                                          double gravity_mps2 = 9.81);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_MODEL_H_

// Scenario files (worlds/scenarios/*.yaml): a mapping run described in one file. See README
// "Scenario files".
#ifndef ODOLAB_TOOLS_LAB_SCENARIO_H_
#define ODOLAB_TOOLS_LAB_SCENARIO_H_

#include <string>
#include <vector>

#include "tools/lab/mapping_run.h"

namespace odolab::tools {

struct Scenario {
  MappingRunOptions run;
  // Which map is "the" map: the one at the odometry poses (the lab's), at the true ones, or at
  // an estimator's (tools/lab/pose_estimator.h).
  MapPoses pose_source = MapPoses::kOdometry;
  std::string source;
  std::vector<Override> mapper_overrides;  // the mapper.* keys applied (scenario set:, --set)
};

// Applies a mapper key to the scenario: mapper.preset (default | lab; resets the resolution to
// the preset's), mapper.resolution (m), mapper.obstacle_side (before_hit | past_hit),
// mapper.pose_source (odometry | truth | ekf | scan_matching | ekf+scan_matching),
// mapper.integration (euler | midpoint | exact_arc), and the EKF's beliefs (mapper/pose_ekf.h):
// mapper.ekf.wheel_noise (m per sqrt(m)), mapper.ekf.slip_fraction, mapper.ekf.range_stddev (m),
// mapper.ekf.ranges (two_sided | upper_bound), mapper.ekf.heading (wheels | gyro),
// mapper.ekf.gyro_noise (rad per sqrt(s)).
// Throws base::InputError naming --set and the key on an unknown key or a bad value.
void ApplyMapperOverride(Scenario& scenario, const Override& o);

// Parses the scenario 'name_or_path' (a shipped name or a .yaml path). Throws base::InputError
// naming the file, line and key.
Scenario LoadScenario(const std::string& name_or_path);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_SCENARIO_H_

// Scenario files (worlds/scenarios/*.yaml): a mapping run described in one file. See README
// "Scenario files".
#ifndef ODOLAB_TOOLS_LAB_SCENARIO_H_
#define ODOLAB_TOOLS_LAB_SCENARIO_H_

#include <string>

#include "tools/lab/mapping_run.h"

namespace odolab::tools {

struct Scenario {
  MappingRunOptions run;
  // Which map is "the" map: the one at the odometry poses (the lab's) or at the true ones.
  PoseSource pose_source = PoseSource::kOdometry;
  std::string source;
};

// Parses the scenario 'name_or_path' (a shipped name or a .yaml path). Throws base::InputError
// naming the file, line and key.
Scenario LoadScenario(const std::string& name_or_path);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_SCENARIO_H_

// Values of the flags several commands share, parsed into odolab's types.
#ifndef ODOLAB_TOOLS_CLI_FLAGS_H_
#define ODOLAB_TOOLS_CLI_FLAGS_H_

#include <string>
#include <vector>

#include "mapper/base/pose2.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

// Parses "X,Y,YAW" (metres, metres, radians) given to 'flag'. Throws base::InputError naming it.
base::Pose2 ParsePose(const std::string& text, const std::string& flag);

// Parses each "KEY=VALUE" given to --set. Throws base::InputError naming --set.
std::vector<Override> ParseOverrides(const std::vector<std::string>& texts);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_FLAGS_H_

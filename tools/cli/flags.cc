#include "tools/cli/flags.h"

#include <cmath>
#include <sstream>

#include "mapper/base/input_error.h"

namespace odolab::tools {

base::Pose2 ParsePose(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  double values[3];
  char comma1 = 0, comma2 = 0;
  in >> values[0] >> comma1 >> values[1] >> comma2 >> values[2];
  if (!in || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof()) {
    throw base::InputError(flag, 0, "",
                           "expected X,Y,YAW (metres, metres, radians), got '" + text + "'");
  }
  for (const double v : values) {
    if (!std::isfinite(v))
      throw base::InputError(flag, 0, "", "values must be finite, got '" + text + "'");
  }
  return {values[0], values[1], base::WrapAngle(values[2])};
}

std::vector<Override> ParseOverrides(const std::vector<std::string>& texts) {
  std::vector<Override> overrides;
  for (const std::string& text : texts) overrides.push_back(ParseOverride(text));
  return overrides;
}

}  // namespace odolab::tools

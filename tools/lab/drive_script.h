// Drive scripts (the input of `odolab drive`): a YAML list of motion steps run in order. See
// README "Drive scripts" for every step and its options.
#ifndef ODOLAB_TOOLS_LAB_DRIVE_SCRIPT_H_
#define ODOLAB_TOOLS_LAB_DRIVE_SCRIPT_H_

#include <memory>
#include <string>

#include "mapper/base/yaml_reader.h"
#include "tools/lab/control/controller.h"

namespace odolab::tools {

// Returns the script at 'path' as one controller. Throws base::InputError naming the file,
// line and key.
std::unique_ptr<Controller> LoadDriveScript(const std::string& path);

// The same from parsed YAML.
std::unique_ptr<Controller> DriveScriptFromYaml(const base::YamlValue& root);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_DRIVE_SCRIPT_H_

// Finding shipped worlds, robots and drive scripts by name ("turtlebot3_world", "waffle_pi",
// "lab_loop") or by path.
#ifndef ODOLAB_TOOLS_LAB_RESOLVE_H_
#define ODOLAB_TOOLS_LAB_RESOLVE_H_

#include <string>
#include <vector>

namespace odolab::tools {

// Returns the folder of shipped data: $ODOLAB_WORLDS if set, else the source tree's worlds/, else
// (the source tree gone: an installed copy) the installed PREFIX/share/odolab/worlds.
std::string WorldsDir();

// Returns the path of world 'name_or_path': a path (it contains '/' or ends in .yaml) as given,
// else WorldsDir()/NAME.yaml. Throws base::InputError naming 'flag' if it does not exist.
std::string ResolveWorld(const std::string& name_or_path, const std::string& flag = "--world");

// The same for robots, named from WorldsDir()/robots/NAME.yaml.
std::string ResolveRobot(const std::string& name_or_path, const std::string& flag = "--robot");

// The same for drive scripts, named from WorldsDir()/scripts/NAME.yaml ("lab_loop").
std::string ResolveScript(const std::string& name_or_path, const std::string& flag = "--script");

// Returns the names of the shipped files of 'subdir' (".": worlds; "robots": robot presets).
std::vector<std::string> ShippedNames(const std::string& subdir);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_RESOLVE_H_

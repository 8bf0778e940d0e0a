#include "tools/lab/resolve.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "mapper/base/input_error.h"

#ifndef ODOLAB_WORLDS_DIR
#error "ODOLAB_WORLDS_DIR must be defined by the build"
#endif

namespace odolab::tools {
namespace {

namespace fs = std::filesystem;

bool LooksLikePath(const std::string& text) {
  return text.find('/') != std::string::npos ||
         (text.size() > 5 && text.substr(text.size() - 5) == ".yaml");
}

std::string Resolve(const std::string& name_or_path, const std::string& subdir,
                    const std::string& what, const std::string& flag) {
  std::error_code ec;
  if (LooksLikePath(name_or_path)) {
    if (!fs::exists(name_or_path, ec)) {
      throw base::InputError(flag, 0, "", what + " file '" + name_or_path + "' does not exist");
    }
    if (!fs::is_regular_file(name_or_path, ec)) {
      // A FIFO would block, a device never end: inputs are regular files.
      throw base::InputError(flag, 0, "",
                             "'" + name_or_path +
                                 "' is not a regular file (a folder, pipe, "
                                 "device or socket), so not a " +
                                 what + " file");
    }
    return name_or_path;
  }
  const fs::path path = fs::path(WorldsDir()) / subdir / (name_or_path + ".yaml");
  if (!fs::is_regular_file(path, ec)) {
    std::string names;
    for (const std::string& name : ShippedNames(subdir))
      names += (names.empty() ? "" : ", ") + name;
    throw base::InputError(flag, 0, "",
                           "no " + what + " named '" + name_or_path + "' (shipped: " + names +
                               "; or give a path to a .yaml file)");
  }
  return path.lexically_normal().string();
}

}  // namespace

std::string WorldsDir() {
  if (const char* env = std::getenv("ODOLAB_WORLDS"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  if (!fs::is_directory(ODOLAB_WORLDS_DIR, ec) &&
      fs::is_directory(ODOLAB_INSTALLED_WORLDS_DIR, ec)) {
    return ODOLAB_INSTALLED_WORLDS_DIR;
  }
  return ODOLAB_WORLDS_DIR;
}

std::string ResolveWorld(const std::string& name_or_path, const std::string& flag) {
  return Resolve(name_or_path, ".", "world", flag);
}

std::string ResolveRobot(const std::string& name_or_path, const std::string& flag) {
  return Resolve(name_or_path, "robots", "robot", flag);
}

std::string ResolveScript(const std::string& name_or_path, const std::string& flag) {
  return Resolve(name_or_path, "scripts", "drive script", flag);
}

std::vector<std::string> ShippedNames(const std::string& subdir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(WorldsDir()) / subdir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace odolab::tools

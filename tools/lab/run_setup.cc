#include "tools/lab/run_setup.h"

#include <filesystem>
#include <limits>
#include <sstream>

#include "mapper/base/input_error.h"
#include "mapper/base/yaml_reader.h"
#include "tools/lab/resolve.h"

namespace odolab::tools {
namespace {

using base::InputError;
using base::YamlValue;

constexpr char kFlag[] = "--set";

std::vector<std::string> Split(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream in(dotted);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

// Sets tree[parts...] = value, creating mappings on the way.
void SetPath(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
             const YAML::Node& value, const std::string& key) {
  if (!node.IsMap() && !node.IsNull() && node.IsDefined()) {
    throw InputError(kFlag, 0, key, "'" + parts[i - 1] + "' is not a section");
  }
  if (i + 1 == parts.size()) {
    node[parts[i]] = value;
    return;
  }
  YAML::Node child = node[parts[i]];
  SetPath(child, parts, i + 1, value, key);
}

// Which tree an override goes to, and the path inside it.
struct Target {
  bool robot = false;
  std::vector<std::string> path;
};

Target TargetOf(const Override& o) {
  const std::vector<std::string> parts = Split(o.key);
  const auto empty_part = std::find(parts.begin(), parts.end(), std::string());
  if (parts.size() < 2 || empty_part != parts.end()) {
    throw InputError(kFlag, 0, o.key,
                     "unknown key (known: seed, robot.KEY, encoder.KEY, lidar.KEY, motor.KEY, "
                     "imu.KEY, floor.KEY)");
  }
  const std::string& head = parts.front();
  if (head == "robot") return {true, {parts.begin() + 1, parts.end()}};
  if (head == "encoder" || head == "lidar" || head == "motor" || head == "imu") {
    return {true, parts};
  }
  if (head == "floor") return {false, parts};
  throw InputError(kFlag, 0, o.key,
                   "unknown key (known: seed, robot.KEY, encoder.KEY, lidar.KEY, motor.KEY, "
                   "imu.KEY, floor.KEY)");
}

std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ".") + p;
  return out;
}

// Re-raises a loader's error about an overridden key as an error of the override.
template <typename Load>
auto LoadWithOverrides(const std::vector<Override>& overrides, bool robot, const Load& load) {
  try {
    return load();
  } catch (const InputError& e) {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
      if (it->key == "seed") continue;
      const Target target = TargetOf(*it);
      if (target.robot != robot) continue;
      const std::string path = Join(target.path);
      if (e.key() == path || e.key().rfind(path + ".", 0) == 0 ||
          e.key().rfind(path + "[", 0) == 0) {
        throw InputError(kFlag, 0, it->key, e.message());
      }
    }
    throw;
  }
}

}  // namespace

std::optional<std::uint64_t> ParseSeed(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  std::uint64_t value = 0;
  for (const char c : text) {
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return std::nullopt;
    value = value * 10 + digit;
  }
  return value;
}

std::string SeedGrammarError(const std::string& text) {
  return "a seed is a whole number from 0 to " +
         std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
}

bool IsMapperKey(const std::string& key) { return key.rfind("mapper.", 0) == 0; }

Override ParseOverride(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError(kFlag, 0, "", "expected KEY=VALUE, got '" + text + "'");
  }
  Override o{text.substr(0, equals), text.substr(equals + 1)};
  if (o.value.empty()) throw InputError(kFlag, 0, o.key, "missing value after '='");
  // Reject unknown keys now; the mapper's keys are `odolab map`'s (tools/lab/scenario.h).
  if (o.key != "seed" && !IsMapperKey(o.key)) TargetOf(o);
  return o;
}

RunSetup LoadRunSetup(const std::string& world, const std::string& robot,
                      const std::vector<Override>& overrides, std::uint64_t seed) {
  const std::string world_path = ResolveWorld(world);
  const std::string robot_path = ResolveRobot(robot);
  const YamlValue world_root = YamlValue::LoadFile(world_path);
  const YamlValue robot_root = YamlValue::LoadFile(robot_path);

  RunSetup setup;
  setup.seed = seed;
  for (const Override& o : overrides) {
    if (o.key == "seed") {
      const std::optional<std::uint64_t> parsed = ParseSeed(o.value);
      if (!parsed) throw InputError(kFlag, 0, o.key, SeedGrammarError(o.value));
      setup.seed = *parsed;
      continue;
    }
    if (IsMapperKey(o.key)) {
      throw InputError(kFlag, 0, o.key, "a mapper key applies to `odolab map` and scenarios only");
    }
    const Target target = TargetOf(o);
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw InputError(kFlag, 0, o.key, "invalid value: " + e.msg);
    }
    YAML::Node root = target.robot ? robot_root.node() : world_root.node();
    if (!root.IsMap()) continue;  // the loader reports the file itself
    SetPath(root, target.path, 0, value, o.key);
  }
  setup.world = LoadWithOverrides(overrides, false, [&] {
    return sim::WorldSpecFromYaml(world_root,
                                  std::filesystem::path(world_path).parent_path().string());
  });
  setup.robot =
      LoadWithOverrides(overrides, true, [&] { return sim::RobotSpecFromYaml(robot_root); });
  return setup;
}

std::shared_ptr<const sim::Model> LoadModel(const std::string& world, const std::string& robot,
                                            const std::vector<Override>& overrides) {
  const RunSetup setup = LoadRunSetup(world, robot, overrides, 1);
  return sim::CompileModel(setup.world, setup.robot);
}

}  // namespace odolab::tools

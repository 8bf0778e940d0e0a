// RunSetup: the world, robot and seed of one run, loaded by name or path with --set overrides
// applied through the same loaders as the files (so an override is checked exactly as the file
// key it replaces would be).
//
// Override keys: robot.KEY (any key of the robot preset, dotted for nested ones:
// robot.nominal.wheel_radius), encoder.KEY, lidar.KEY, motor.KEY (the preset's sections),
// floor.KEY (the world's floor: floor.mu), and seed.
#ifndef ODOLAB_TOOLS_LAB_RUN_SETUP_H_
#define ODOLAB_TOOLS_LAB_RUN_SETUP_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/robot_spec.h"
#include "sim/world_spec.h"

namespace odolab::tools {

struct Override {
  std::string key;    // as written: "robot.wheel_radius_left"
  std::string value;  // YAML text: "0.0325", "gaussian", "[1, 2]"
};

// Whether 'key' is one of the mapper's (mapper.preset, ...: tools/lab/scenario.h), which only a
// mapping run takes; LoadRunSetup rejects them.
bool IsMapperKey(const std::string& key);

// The one grammar of a seed, for --seed, --set seed= and a scenario's seed: a whole number
// from 0 to 2^64 - 1 in decimal digits (never a sign, a hex form or an exponent). Returns
// std::nullopt for anything else.
std::optional<std::uint64_t> ParseSeed(const std::string& text);
// "a seed is a whole number from 0 to 18446744073709551615, got 'TEXT'"
std::string SeedGrammarError(const std::string& text);

// Parses "KEY=VALUE" as given to --set. Throws base::InputError naming --set.
Override ParseOverride(const std::string& text);

struct RunSetup {
  sim::WorldSpec world;
  sim::RobotSpec robot;
  std::uint64_t seed = 1;
};

// Loads the world and robot (names or paths) and applies 'overrides' in order; 'seed' unless an
// override sets it. Throws base::InputError naming the file, or --set and the key.
RunSetup LoadRunSetup(const std::string& world, const std::string& robot,
                      const std::vector<Override>& overrides, std::uint64_t seed);

// Loads the world and robot as LoadRunSetup does and compiles them into a model (sim/model.h).
std::shared_ptr<const sim::Model> LoadModel(const std::string& world, const std::string& robot,
                                            const std::vector<Override>& overrides = {});

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_RUN_SETUP_H_

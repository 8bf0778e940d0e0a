// Test helper: the paths of the shipped worlds and robot presets (worlds/), for the tests of the
// layers below tools/lab (which resolves names for the commands).
#ifndef ODOLAB_TESTS_SHIPPED_FILES_H_
#define ODOLAB_TESTS_SHIPPED_FILES_H_

#include <string>

namespace odolab::testing {

// Returns the path of the shipped world 'name' (worlds/NAME.yaml).
inline std::string ShippedWorld(const std::string& name) {
  return std::string(ODOLAB_TEST_WORLDS_DIR) + "/" + name + ".yaml";
}

// Returns the path of the shipped robot preset 'name' (worlds/robots/NAME.yaml).
inline std::string ShippedRobot(const std::string& name) {
  return std::string(ODOLAB_TEST_WORLDS_DIR) + "/robots/" + name + ".yaml";
}

}  // namespace odolab::testing

#endif  // ODOLAB_TESTS_SHIPPED_FILES_H_

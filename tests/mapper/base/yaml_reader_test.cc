// Tests for mapper/base/yaml_reader.h.
#include "mapper/base/yaml_reader.h"

#include <gtest/gtest.h>

namespace odolab::base {
namespace {

TEST(YamlReaderTest, ChildrenCarryTheirLineAndDottedKey) {
  const YamlValue root = YamlValue::LoadString("a:\n  b:\n    - 1\n    - 2.5\n", "f.yaml");
  const YamlValue second = root["a"]["b"].Elements()[1];
  EXPECT_EQ(second.key(), "a.b[1]");
  EXPECT_EQ(second.line(), 4);
  EXPECT_DOUBLE_EQ(second.Double(), 2.5);
}

TEST(YamlReaderTest, AMissingKeyReportsItsParentsLine) {
  const YamlValue root = YamlValue::LoadString("x: 1\nsection:\n  y: 2\n", "f.yaml");
  try {
    root["section"]["z"].Double();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);  // the section's mapping starts on line 3
    EXPECT_EQ(e.key(), "section.z");
    EXPECT_STREQ(e.what(), "f.yaml:3: section.z: missing (expected a number)");
  }
}

TEST(YamlReaderTest, UnknownKeyMessageListsTheAllowedKeys) {
  const YamlValue root = YamlValue::LoadString("alpha: 1\nbetta: 2\n", "f.yaml");
  try {
    root.RequireMap({"alpha", "beta"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.yaml:2: betta: unknown key (allowed here: alpha, beta)");
  }
}

TEST(YamlReaderTest, IntegersRejectFractions) {
  const YamlValue root = YamlValue::LoadString("n: 2.5\n", "f.yaml");
  EXPECT_THROW(root["n"].Int(), InputError);
}

TEST(YamlReaderTest, EmptyDocumentIsNotAMapping) {
  const YamlValue root = YamlValue::LoadString("", "f.yaml");
  EXPECT_THROW(root.RequireMap({"a"}), InputError);
}

// A list with a limit: more elements than allowed fail before any is built, naming the count;
// a missing list fails as a missing one (the world fuzzer's find: it used to throw YAML's own).
TEST(YamlReaderTest, ElementsWithALimitCountFirstAndMissingIsMissing) {
  const YamlValue root = YamlValue::LoadString("points: [[0, 0], [1, 0], [1, 1]]\n", "w.yaml");
  EXPECT_EQ(root["points"].Elements(3, "points").size(), 3u);
  try {
    root["points"].Elements(2, "points");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "w.yaml:1: points: 3 points; at most 2");
  }
  try {
    root["absent"].Elements(2, "points");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent: missing (expected a list)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace odolab::base

// Tests for tools/lab/run_setup.h: --set overrides go through the same loaders as the files.
#include "tools/lab/run_setup.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "mapper/base/input_error.h"

namespace odolab::tools {
namespace {

using base::InputError;

RunSetup Load(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(ParseOverride(s));
  return LoadRunSetup("calibration_hall", "waffle_pi", overrides, 7);
}

void ExpectSetError(const std::vector<std::string>& sets, const std::string& key,
                    const std::string& fragment) {
  try {
    Load(sets);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RunSetupTest, TheIssuesKeysOverrideTheFiles) {
  const RunSetup setup = Load({"robot.wheel_radius_left=0.0325", "robot.wheel_radius_right=0.0335",
                               "robot.wheel_separation=0.29", "robot.nominal.wheel_radius=0.034",
                               "robot.nominal.wheel_separation=0.28", "floor.mu=0.1",
                               "encoder.ticks_per_rev=1024", "lidar.noise=datasheet", "seed=42"});
  EXPECT_DOUBLE_EQ(setup.robot.wheel_radius_left, 0.0325);
  EXPECT_DOUBLE_EQ(setup.robot.wheel_radius_right, 0.0335);
  EXPECT_DOUBLE_EQ(setup.robot.wheel_separation, 0.29);
  EXPECT_DOUBLE_EQ(setup.robot.nominal.wheel_radius, 0.034);
  EXPECT_DOUBLE_EQ(setup.robot.nominal.wheel_separation, 0.28);
  EXPECT_DOUBLE_EQ(setup.world.floor_mu, 0.1);
  EXPECT_EQ(setup.robot.encoder.ticks_per_rev, 1024);
  EXPECT_EQ(setup.robot.lidar.noise, sim::RangeNoise::kDatasheet);
  EXPECT_EQ(setup.seed, 42u);
}

TEST(RunSetupTest, WithoutOverridesTheFilesAndSeedStand) {
  const RunSetup setup = Load({});
  EXPECT_DOUBLE_EQ(setup.robot.wheel_radius_left, 0.033);
  EXPECT_EQ(setup.seed, 7u);
  EXPECT_DOUBLE_EQ(setup.world.floor_mu, 0.8);
}

TEST(RunSetupTest, LaterOverridesWin) {
  EXPECT_DOUBLE_EQ(Load({"floor.mu=0.3", "floor.mu=0.2"}).world.floor_mu, 0.2);
}

TEST(RunSetupTest, BadOverridesNameTheKey) {
  ExpectSetError({"robot.wheel_radius_lft=0.03"}, "robot.wheel_radius_lft", "unknown key");
  ExpectSetError({"lidar.noise=loud"}, "lidar.noise", "must be none, gaussian or datasheet");
  ExpectSetError({"floor.mu=-1"}, "floor.mu", "must be > 0");
  ExpectSetError({"floor.mu=abc"}, "floor.mu", "expected a number");
  ExpectSetError({"encoder.ticks_per_rev=0"}, "encoder.ticks_per_rev", "must lie in");
  ExpectSetError({"robot.nominal.wheel_radius=.nan"}, "robot.nominal.wheel_radius", "finite");
  // One seed grammar everywhere (--seed, --set seed=, a scenario's seed): decimal digits only.
  ExpectSetError({"seed=-3"}, "seed", "a seed is a whole number from 0 to 18446744073709551615");
  ExpectSetError({"seed=x"}, "seed", "got 'x'");
  ExpectSetError({"seed=0x10"}, "seed", "got '0x10'");
  ExpectSetError({"seed=1e3"}, "seed", "got '1e3'");
  ExpectSetError({"seed=18446744073709551616"}, "seed", "got '18446744073709551616'");
  ExpectSetError({"gravity=3"}, "gravity", "unknown key");
  ExpectSetError({"world.name=x"}, "world.name", "unknown key");
}

TEST(RunSetupTest, MalformedOverridesAreRejectedWhenParsed) {
  EXPECT_THROW(ParseOverride("floor.mu"), InputError);
  EXPECT_THROW(ParseOverride("=3"), InputError);
  EXPECT_THROW(ParseOverride("floor.mu="), InputError);
  EXPECT_THROW(ParseOverride("colour=red"), InputError);
}

}  // namespace
}  // namespace odolab::tools

namespace odolab::tools {
namespace {

TEST(ParseSeedTest, DecimalDigitsFromZeroToTwoToTheSixtyFourMinusOne) {
  EXPECT_EQ(ParseSeed("0"), 0u);
  EXPECT_EQ(ParseSeed("007"), 7u);
  EXPECT_EQ(ParseSeed("000000000000000000001"), 1u);
  EXPECT_EQ(ParseSeed("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  for (const char* bad : {"", "-1", "+1", "0x10", "1e3", " 1", "1 ", "18446744073709551616",
                          "99999999999999999999"}) {
    EXPECT_FALSE(ParseSeed(bad).has_value()) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace odolab::tools

// Tests for tools/cli/replay.h on the real Intel Research Lab log (../shared/data/intel.gfs.log).
#include "tools/cli/replay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "tests/temp_files.h"

namespace odolab::tools {
namespace {

std::string IntelLog() { return std::string(ODOLAB_TEST_SHARED_DIR) + "/data/intel.gfs.log"; }

TEST(ReplayTest, IntelLabMapIsConsistentWithItsScans) {
  if (!std::filesystem::exists(IntelLog())) {
    GTEST_SKIP() << "the Intel log is not at " << IntelLog() << " (it lives in ../shared/data)";
  }
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = IntelLog();
  options.out_dir = (dir / "out").string();
  std::ostringstream log;
  const nlohmann::json summary = RunReplay(options, log);
  EXPECT_EQ(summary["scans"], 910);
  // The building is about 30 m x 30 m (the occupied cells between their 1st and 99th percentiles).
  const auto& b = summary["bounds_m_1_to_99_percent"];
  EXPECT_NEAR(b[2].get<double>() - b[0].get<double>(), 30.0, 3.0);
  EXPECT_NEAR(b[3].get<double>() - b[1].get<double>(), 30.0, 3.0);
  EXPECT_GE(summary["hit_consistency_tol1"].get<double>(), 0.9);
  EXPECT_GE(summary["hit_consistency"].get<double>(), 0.6);
  for (const char* name : {"map.pgm", "map.yaml", "map.png", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;
  }
}

TEST(ReplayTest, LabPresetReplaysToo) {
  if (!std::filesystem::exists(IntelLog())) GTEST_SKIP() << "no Intel log at " << IntelLog();
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = IntelLog();
  options.out_dir = (dir / "out").string();
  options.preset = "lab";
  std::ostringstream log;
  EXPECT_GE(RunReplay(options, log)["hit_consistency_tol1"].get<double>(), 0.9);
}

}  // namespace
}  // namespace odolab::tools

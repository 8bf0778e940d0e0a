// Tests for tools/cli/sweep.h: grids, predictions, and sharding that changes nothing.
#include "tools/cli/sweep.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"

namespace odolab::tools {
namespace {

using odolab::testing::ReadAll;

SweepOptions Options(const std::filesystem::path& out) {
  SweepOptions options;
  options.experiment = "radius";
  options.axes = {ParseSweepAxis("robot.wheel_radius_left=0.0325,0.033"),
                  ParseSweepAxis("floor.mu=0.8,0.3")};
  options.trials = 3;
  options.seed = 5;
  options.jobs = 2;
  options.out_dir = out.string();
  return options;
}

TEST(SweepTest, ShardsMergeIntoExactlyTheUnshardedResult) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  RunSweep(Options(dir / "whole"), log);
  std::vector<std::string> parts;
  for (int k = 0; k < 3; ++k) {
    SweepOptions shard = Options(dir / ("part" + std::to_string(k)));
    shard.shard = k;
    shard.shards = 3;
    shard.jobs = 1;
    RunSweep(shard, log);
    EXPECT_FALSE(std::filesystem::exists(dir / ("part" + std::to_string(k)) / "sweep.csv"));
    parts.push_back(shard.out_dir);
  }
  MergeSweep({parts[2], parts[0], parts[1]}, (dir / "merged").string(), log);
  for (const char* name : {"trials.csv", "sweep.csv", "sweep.md"}) {
    EXPECT_TRUE(ReadAll(dir / "whole" / name) == ReadAll(dir / "merged" / name)) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "merged" / "sweep.png"));
  // A missing shard is an error, not a smaller result.
  EXPECT_THROW(MergeSweep({parts[0], parts[1]}, (dir / "bad").string(), log), base::InputError);
}

TEST(SweepTest, SummaryHasTheBiasAndThePrediction) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  RunSweep(Options(dir), log);
  std::ifstream csv(dir / "sweep.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "point,robot.wheel_radius_left,floor.mu,trials,failed,mean_m,std_m,ci95_lo_m,ci95_hi_m,"
            "truth_m,bias_m,relative_bias,predicted_bias_m,quantization_bound_m");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, ',');) f.push_back(field);
    ASSERT_EQ(f.size(), 14u);
    EXPECT_EQ(f[4], "0");  // no failed trial in the hall
    const double bias = std::stod(f[10]);
    const double predicted = std::stod(f[12]);
    if (f[1] == "0.0325") {
      EXPECT_LT(predicted, -1e-4);  // unequal wheels: the arc's chord makes r low
      if (f[2] == "0.8") {
        EXPECT_NEAR(bias, predicted, 0.2 * std::abs(predicted));
      }
    } else {
      EXPECT_EQ(predicted, 0.0);  // equal wheels, no slip: no bias predicted
    }
    EXPECT_LT(bias, 0.0);  // and every bias here is low: slip and arcs both shorten x per phi
    EXPECT_GT(std::stod(f[13]), 0.0);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST(SweepTest, BadAxesAreRejected) {
  EXPECT_THROW(ParseSweepAxis("floor.mu"), base::InputError);
  EXPECT_THROW(ParseSweepAxis("floor.mu=0.1,,0.2"), base::InputError);
  EXPECT_THROW(ParseSweepAxis("gravity=1,2"), base::InputError);
  const auto dir = odolab::testing::FreshDir();
  SweepOptions options = Options(dir);
  options.axes = {ParseSweepAxis("floor.mu=0.8,-1")};
  std::ostringstream log;
  EXPECT_THROW(RunSweep(options, log), base::InputError);  // checked before any trial runs
  EXPECT_FALSE(std::filesystem::exists(dir / "trials.csv"));
}

}  // namespace
}  // namespace odolab::tools

namespace odolab::tools {
namespace {

// The sizes the adversarial run found overflowing a 32-bit count: 4096 points x 524288 trials
// (2^31 items, which wrapped to zero and wrote five files of zeros) is refused by its count,
// computed without overflow.
TEST(SweepTest, SizesPastTheLimitsAreRefusedByTheirTrueCount) {
  std::vector<SweepAxis> axes(2);
  for (SweepAxis& a : axes) {
    a.key = "floor.mu";
    for (int i = 0; i < 64; ++i) a.values.push_back(std::to_string(i + 1));
  }
  EXPECT_EQ(GridPointCount(axes), 4096);
  try {
    CheckSweepSize(axes, 524288, 1);
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.message(),
              "4096 grid points x 524288 trials = 2147483648 trials; a sweep runs at most "
              "10000000 in all");
  }
  EXPECT_NO_THROW(CheckSweepSize(axes, 2441, 1));  // 9,998,336 trials
  EXPECT_THROW(CheckSweepSize(axes, 2442, 1), base::InputError);
  // More shards than trials; a grid past 10,000 points; a product that would overflow 64 bits.
  EXPECT_THROW(CheckSweepSize(axes, 1, 4097), base::InputError);
  EXPECT_NO_THROW(CheckSweepSize(axes, 1, 4096));
  std::vector<SweepAxis> huge(11, axes[0]);  // 64^11 = 2^66 points
  EXPECT_EQ(GridPointCount(huge), std::numeric_limits<std::int64_t>::max());
  EXPECT_THROW(CheckSweepSize(huge, 1, 1), base::InputError);
}

// A part's row that is another shard's work is refused like a repeated one.
TEST(SweepTest, APartsRowsMustBeItsOwnShardsWork) {
  const auto dir = odolab::testing::FreshDir();
  const std::filesystem::path part = dir / "part";
  std::filesystem::create_directories(part);
  const std::filesystem::path source = std::filesystem::path(ODOLAB_TEST_WORLDS_DIR).parent_path() /
                                       "tests" / "bad_inputs" / "sweep_part_bad_point";
  std::string meta = odolab::testing::ReadAll(source / "sweep.json");
  // Shard 0 of 2 owns item 0 (point 0, trial 0); item 1 is shard 1's.
  std::string csv = odolab::testing::ReadAll(source / "trials.csv");
  csv.replace(csv.find("\n7,0.5,0,"), 9, "\n0,0.5,1,");
  odolab::testing::WriteFile(part / "sweep.json", meta);
  odolab::testing::WriteFile(part / "trials.csv", csv);
  std::ostringstream log;
  try {
    MergeSweep({part.string()}, (dir / "merged").string(), log);
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 0 trial 1 is not shard 0's work"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "merged"));
}

}  // namespace
}  // namespace odolab::tools

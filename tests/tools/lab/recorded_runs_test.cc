// Tests for tools/lab/calibration/recorded_runs.h: the lab's run segmentation and arithmetic
// against hand-made recordings with known ticks.
#include "tools/lab/calibration/recorded_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace odolab::tools {
namespace {

// Ticks at 30 Hz from t = 0 for 'seconds', both wheels at 'rate' ticks per message during
// [move_from, move_to), starting at 'start' (which may be near the int32 limit).
std::vector<base::EncoderSample> Ticks(double seconds, double move_from, double move_to, int rate,
                                       std::int32_t start, int turn = 1) {
  std::vector<base::EncoderSample> ticks;
  std::uint32_t left = static_cast<std::uint32_t>(start), right = left;
  for (int i = 0; i * (1.0 / 30) < seconds; ++i) {
    const double t = i / 30.0;
    if (t >= move_from && t < move_to) {
      left += static_cast<std::uint32_t>(turn == 1 ? rate : -rate);
      right += static_cast<std::uint32_t>(rate);
    }
    ticks.push_back({t, static_cast<std::int32_t>(left), static_cast<std::int32_t>(right)});
  }
  return ticks;
}

TEST(RecordedRunsTest, ARunIsFromTheFirstCommandToTheZeroOneAndCountsEveryStep) {
  // Moving 100 ticks per message from t = 1.0 to 3.0 (60 messages): 6000 ticks per wheel.
  const auto ticks = Ticks(5.0, 1.0, 3.0, 100, 0);
  const std::vector<CommandSample> commands = {{0.5, {0.0, 0.0}},
                                               {0.95, {0.1, 0.0}},
                                               {2.0, {0.1, 0.0}},
                                               {3.05, {0.0, 0.0}},
                                               {4.0, {0.0, 0.0}}};
  const auto runs = FindRuns(ticks, commands, RunMotion::kStraight);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_DOUBLE_EQ(runs[0].start_s, 0.95);
  EXPECT_DOUBLE_EQ(runs[0].end_s, 3.05);
  EXPECT_EQ(runs[0].left_ticks, 6000);
  EXPECT_EQ(runs[0].right_ticks, 6000);
  // r = 2 x / (dphi_r + dphi_l): 6000 ticks a wheel over x = 2 pi r * 6000 / 4096.
  const double x = 2 * M_PI * 0.033 * 6000 / 4096;
  EXPECT_NEAR(RadiusFromRun(runs[0], x, 4096), 0.033, 1e-15);
  // No turn was commanded: no separation run.
  EXPECT_TRUE(FindRuns(ticks, commands, RunMotion::kTurn).empty());
}

TEST(RecordedRunsTest, CountersThatWrapAndStartAnywhereGiveTheSameRun) {
  const std::vector<CommandSample> commands = {{0.95, {0.1, 0.0}}, {3.05, {0.0, 0.0}}};
  const auto plain = FindRuns(Ticks(5.0, 1.0, 3.0, 100, 0), commands, RunMotion::kStraight);
  const auto wrapping =
      FindRuns(Ticks(5.0, 1.0, 3.0, 100, std::numeric_limits<std::int32_t>::max() - 2500), commands,
               RunMotion::kStraight);
  ASSERT_EQ(wrapping.size(), 1u);
  EXPECT_EQ(wrapping[0].left_ticks, plain[0].left_ticks);
  EXPECT_EQ(wrapping[0].right_ticks, plain[0].right_ticks);
}

TEST(RecordedRunsTest, DroppedMessagesMergeStepsAndShowAsAGap) {
  auto ticks = Ticks(5.0, 1.0, 3.0, 100, 13922);
  // Drop every message in [1.5, 2.5): the one after the gap carries their ticks.
  std::vector<base::EncoderSample> kept;
  for (const base::EncoderSample& m : ticks) {
    if (m.stamp_s < 1.5 || m.stamp_s >= 2.5) kept.push_back(m);
  }
  const std::vector<CommandSample> commands = {{0.95, {0.1, 0.0}}, {3.05, {0.0, 0.0}}};
  const auto runs = FindRuns(kept, commands, RunMotion::kStraight);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].left_ticks, 6000);
  EXPECT_NEAR(runs[0].longest_gap_s, 31.0 / 30, 1e-9);
}

TEST(RecordedRunsTest, TicksAfterTheZeroCommandCountOnlyUntilRest) {
  // Still rolling for a second after the zero command (as the course's own bag).
  const auto ticks = Ticks(6.0, 1.0, 4.0, 100, 0);
  const std::vector<CommandSample> commands = {{0.95, {0.1, 0.0}}, {3.05, {0.0, 0.0}}};
  const auto lab = FindRuns(ticks, commands, RunMotion::kStraight);
  const auto rest = FindRuns(ticks, commands, RunMotion::kStraight, RunEnd::kWheelsAtRest);
  ASSERT_EQ(lab.size(), 1u);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(lab[0].left_ticks, 100 * 62);   // the moving messages up to 3.05 s: t = 1.0 .. 3.0333
  EXPECT_EQ(rest[0].left_ticks, 100 * 90);  // all 90 moving messages
  EXPECT_NEAR(rest[0].end_s, 4.0, 1e-9);    // the first message showing rest
}

TEST(RecordedRunsTest, TurnsGiveTheSeparationAndRunsAreSeparate) {
  // Two turning runs, left wheel backwards: 3000 ticks each way per run.
  auto ticks = Ticks(8.0, 1.0, 2.0, 100, 0, -1);
  const auto second = Ticks(8.0, 5.0, 6.0, 100, 0, -1);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if (ticks[i].stamp_s >= 4.0) {  // the second run continues from the first's counts
      ticks[i].left_ticks = ticks[i].left_ticks + second[i].left_ticks;
      ticks[i].right_ticks = ticks[i].right_ticks + second[i].right_ticks;
    }
  }
  const std::vector<CommandSample> commands = {{0.95, {0.0, 0.5}},
                                               {2.05, {0.0, 0.0}},
                                               {4.95, {0.0, 0.5}},
                                               {6.05, {0.0, 0.0}},
                                               {7.0, {0.0, 0.5}}};
  const auto runs = FindRuns(ticks, commands, RunMotion::kTurn);
  ASSERT_EQ(runs.size(), 2u);  // the third is still commanded at the end: left out
  for (const RecordedRun& run : runs) {
    EXPECT_EQ(run.left_ticks, -3000);
    EXPECT_EQ(run.right_ticks, 3000);
    // b = r (dphi_r - dphi_l) / (2 pi N): with N chosen so that b is 0.287.
    const double dphi = 2 * M_PI * 6000 / 4096;
    const double turns = 0.033 * dphi / (2 * M_PI * 0.287);
    EXPECT_NEAR(SeparationFromRun(run, turns, 0.033, 4096), 0.287, 1e-15);
  }
}

}  // namespace
}  // namespace odolab::tools

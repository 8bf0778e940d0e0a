// Tests for mapper/relations.h: the relations file's grammar and the relative pose error against
// closed-form relations.
#include "mapper/relations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mapper/base/input_error.h"

namespace odolab::mapper {
namespace {

TEST(RelationsTest, ParsesTheBenchmarksEightFields) {
  const std::vector<Relation> r = ParseRelations(
      "# the Intel relations' first lines\n"
      "976052905.167303 976052911.885496 -0.056990 -0.128430 0.000000 0.000000 0.000000 "
      "-1.682210\n\n"
      "976052896.784509 976052905.167303 -0.153130 -0.051420 0 0 0 -2.405850\r\n",
      "intel.relations");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].line, 2);
  EXPECT_DOUBLE_EQ(r[0].t1_s, 976052905.167303);
  EXPECT_DOUBLE_EQ(r[0].t2_s, 976052911.885496);
  EXPECT_DOUBLE_EQ(r[0].delta.x_m, -0.056990);
  EXPECT_DOUBLE_EQ(r[0].delta.y_m, -0.128430);
  EXPECT_DOUBLE_EQ(r[0].delta.yaw_rad, -1.682210);
  EXPECT_EQ(r[1].line, 4);
  EXPECT_DOUBLE_EQ(r[1].delta.yaw_rad, -2.405850);
}

TEST(RelationsTest, ABadLineIsNamedByFileAndLine) {
  for (const auto& [text, line, fragment] :
       {std::tuple{"1 2 0 0 0 0 0 0\n1 2 0 0 0 0 0\n", 2, "got 7"},
        std::tuple{"1 2 0 0 0 0 0 0 9\n", 1, "got more"},
        std::tuple{"\n1 2 x 0 0 0 0 0\n", 2, "got 'x'"},
        std::tuple{"1 2 0 0 0.5 0 0 0\n", 1, "outside the plane"},
        std::tuple{"1 2 nan 0 0 0 0 0\n", 1, "got 'nan'"}}) {
    try {
      ParseRelations(text, "r.txt");
      ADD_FAILURE() << text;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), "r.txt");
      EXPECT_EQ(e.line(), line) << text;
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

// Poses on a circle; relations between them computed in closed form: an exact estimate scores
// zero, one pose moved by (dx, dy, dyaw) in its own frame scores that error on the relations
// that end at it (and the relation's frame turns it on those that start there).
TEST(RelationsTest, TheErrorOfAKnownOffsetIsThatOffset) {
  std::vector<double> stamps;
  std::vector<base::Pose2> truth;
  for (int i = 0; i < 20; ++i) {
    const double a = 0.3 * i;
    stamps.push_back(100.0 + 0.5 * i);
    truth.push_back({2.0 * std::cos(a), 2.0 * std::sin(a), a + std::numbers::pi / 2});
  }
  std::vector<Relation> relations;
  for (int i = 0; i + 1 < 20; ++i) {
    relations.push_back(
        {i + 1, stamps[i], stamps[i + 1], truth[i].Inverse().Compose(truth[i + 1])});
  }
  relations.push_back({99, 1.0, 2.0, {}});  // timestamps that are not the estimate's
  const RelativePoseError exact = CompareToRelations(relations, stamps, truth);
  EXPECT_EQ(exact.relations, 20);
  EXPECT_EQ(exact.used, 19);
  EXPECT_LT(exact.translation_m.max, 1e-12);
  EXPECT_LT(exact.rotation_rad.max, 1e-12);

  std::vector<base::Pose2> moved = truth;
  moved[10] = truth[10].Compose({0.03, -0.04, 0.02});  // 5 cm and 0.02 rad in its own frame
  const RelativePoseError e = CompareToRelations(relations, stamps, moved);
  // Relation 9 -> 10: the error is exactly the offset. Relation 10 -> 11: the offset's inverse
  // seen from 11: |translation| = |R(-0.02) (-(0.03, -0.04)) + ...|, so check the sum of
  // rotations and the relation ending at 10 by itself.
  EXPECT_NEAR(e.rotation_rad.max, 0.02, 1e-12);
  EXPECT_NEAR(e.rotation_rad.mean, 2 * 0.02 / 19, 1e-12);
  const RelativePoseError ending = CompareToRelations({relations[9]}, stamps, moved);
  EXPECT_NEAR(ending.translation_m.mean, 0.05, 1e-12);
  EXPECT_NEAR(ending.translation_m.mean_squared, 0.0025, 1e-12);
  // A stamp off by less than the tolerance still matches; by more, not.
  std::vector<double> shifted = stamps;
  for (double& t : shifted) t += 5e-5;
  EXPECT_EQ(CompareToRelations(relations, shifted, truth).used, 19);
  for (double& t : shifted) t += 1e-4;
  EXPECT_EQ(CompareToRelations(relations, shifted, truth).used, 0);
}

}  // namespace
}  // namespace odolab::mapper

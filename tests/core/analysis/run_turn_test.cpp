// core/analysis/run_turn.h on the tilted plate through rotate-slot (tests/core/tilted_plate_path.h):
// at a tilt theta about y the tab needs 6 / cos(theta) + 10 tan(theta) - 5 whatever the
// robot's translation, untilted 1.0 (models/rotate-slot/README.md). One run turn must
// remove the tilt: J below the translation-only bound and within a few per cent of 1.0,
// the turn kept about as large as the tilt, the path still valid, start and goal untouched.

#include "core/analysis/run_turn.h"

#include <cmath>

#include <gtest/gtest.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/analysis/local_optimiser.h"
#include "core/path/path_verifier.h"
#include "tests/core/tilted_plate_path.h"

namespace nudge {
namespace {

using Eigen::Vector3d;

class RunTurn : public ::testing::TestWithParam<double> {};

TEST_P(RunTurn, RemovesTheTiltOfThePlateThroughRotateSlot) {
  const double theta_deg = GetParam();
  const planner_testing::TiltedPlatePath t = planner_testing::TiltedPlateThroughRotateSlot(theta_deg);
  const ConfigSpace space = ConfigSpace::FromScene(t.scene, t.options);
  ASSERT_LT(t.tab, 2u);
  const double resolution = *t.options.resolution;
  const auto checker = collision::MakeBulletChecker(t.scene);
  ASSERT_TRUE(VerifyPath(*checker, space, t.path, resolution).valid);
  const auto analyser = collision::MakePenetrationAnalyser(t.scene, *checker);
  std::vector<double> weights(2, 0.0);
  weights[t.tab] = 1.0;

  Path path = t.path;
  const RunTurnResult r = TurnBindingRun(*checker, space, *analyser, path, resolution, weights, resolution / 100);
  std::printf("  tilt %.1f deg: %.4f -> %.4f (translation alone >= %.4f), turn %.3f deg, way %d, widen %d, %d evaluations\n",
              theta_deg, r.objective_before, r.objective_after, t.needed, r.angle_rad * 180.0 / M_PI, r.way, r.widen,
              r.evaluations);
  ASSERT_TRUE(r.improved);
  EXPECT_NEAR(r.objective_before, t.needed + 0.2, 1e-9);
  EXPECT_NEAR(PlayObjective(path, weights), r.objective_after, 1e-12);
  EXPECT_LT(r.objective_after, t.needed - 0.25 * (t.needed - 1.0));
  EXPECT_LT(r.objective_after, 1.05);
  EXPECT_GE(r.objective_after, 0.98);
  // The turn that removes the tilt is about as large as the tilt.
  EXPECT_NEAR(r.angle_rad * 180.0 / M_PI, theta_deg, 0.5);
  EXPECT_TRUE(VerifyPath(*checker, space, path, resolution).valid);
  ASSERT_EQ(path.size(), t.path.size());
  EXPECT_EQ(path.front().robot.position, t.path.front().robot.position);
  EXPECT_EQ(path.front().robot.rotation.coeffs(), t.path.front().robot.rotation.coeffs());
  EXPECT_EQ(path.back().robot.position, t.path.back().robot.position);
  EXPECT_EQ(path.back().robot.rotation.coeffs(), t.path.back().robot.rotation.coeffs());

  // Deterministic: the same call gives the same path.
  Path again = t.path;
  TurnBindingRun(*checker, space, *analyser, again, resolution, weights, resolution / 100);
  for (std::size_t j = 0; j < path.size(); ++j) {
    EXPECT_EQ(again[j].robot.position, path[j].robot.position);
    EXPECT_EQ(again[j].offsets, path[j].offsets);
  }
}

INSTANTIATE_TEST_SUITE_P(Tilts, RunTurn, ::testing::Values(1.0, 2.0));

TEST(RunTurnNothingToTurn, APathWithoutOffsetsIsLeftAlone) {
  const planner_testing::TiltedPlatePath t = planner_testing::TiltedPlateThroughRotateSlot(2.0);
  const ConfigSpace space = ConfigSpace::FromScene(t.scene, t.options);
  const auto checker = collision::MakeBulletChecker(t.scene);
  const auto analyser = collision::MakePenetrationAnalyser(t.scene, *checker);
  Path path = t.path;
  for (Configuration& c : path) c.offsets.assign(2, Vector3d::Zero());
  const Path before = path;
  const RunTurnResult r =
      TurnBindingRun(*checker, space, *analyser, path, *t.options.resolution, {1.0, 1.0}, 0.002);
  EXPECT_FALSE(r.improved);
  EXPECT_EQ(r.evaluations, 0);
  for (std::size_t j = 0; j < path.size(); ++j) EXPECT_EQ(path[j].robot.position, before[j].robot.position);
}

}  // namespace
}  // namespace nudge

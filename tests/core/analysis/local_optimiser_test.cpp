// core/analysis/local_optimiser.h on a path that holds a tilt (tests/core/tilted_plate_path.h): the
// plate tilted 2 deg through rotate-slot needs 1.353 of the tab whatever the robot's
// translation; untilted 1.0 (models/rotate-slot/README.md). Only turning the robot back
// gets below 1.353: the run turn (core/analysis/run_turn.h) must bring it within 5 % of 1.0.

#include "core/analysis/local_optimiser.h"

#include <cmath>

#include <gtest/gtest.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/path/path_verifier.h"
#include "tests/core/tilted_plate_path.h"
#include "tests/support/judged_path.h"

namespace nudge {
namespace {

using Eigen::Vector3d;

TEST(LocalOptimiser, TurnsATiltedPlateBackThroughRotateSlot) {
  const planner_testing::TiltedPlatePath t = planner_testing::TiltedPlateThroughRotateSlot(2.0);
  const Scene& scene = t.scene;
  const PlannerOptions& options = t.options;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  ASSERT_EQ(space.PartCount(), 2u);
  ASSERT_LT(t.tab, 2u);
  const std::size_t tab = t.tab;
  const double needed = t.needed;  // 1.353
  const Path& path = t.path;
  const auto checker = collision::MakeBulletChecker(scene);
  ASSERT_TRUE(VerifyPath(*checker, space, path, *options.resolution / 10).valid);

  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  std::vector<double> weights(2, 0.0);
  weights[tab] = 1.0;
  const LocalOptimiserResult r =
      OptimisePlayLocally(*checker, space, path, *options.resolution, weights, analyser.get());
  std::printf("  tab: %.4f -> %.4f (translation alone: >= %.4f; truth 1.0)\n", r.objective_before,
              r.objective_after, needed);
  std::printf("  rounds %d, accepted %d, run turns %d\n", r.rounds, r.rounds_accepted, r.run_turns);
  EXPECT_GE(r.run_turns, 1);
  EXPECT_TRUE(r.verified);
  EXPECT_LT(r.objective_after, needed - 0.05);  // below what translation alone can reach
  EXPECT_LT(r.objective_after, 1.05);            // within 5 % of the truth
  EXPECT_GE(r.objective_after, 1.0 * 0.98);      // and not below it (bar the checker's tolerance)
  EXPECT_TRUE(VerifyPath(*checker, space, r.path, *options.resolution / 10).valid);
  judge::ExpectJudgedFree(path, scene, space.InterpolationMode(), *options.resolution, checker->ContactTolerance());
  judge::ExpectJudgedFree(r.path, scene, space.InterpolationMode(), *options.resolution, checker->ContactTolerance());
  EXPECT_NEAR(PlayObjective(r.path, weights), r.objective_after, 1e-12);
}

// A stop already reached (the budget min-play gives an optimisation, spent): no round, no
// run turn, and what comes back is still a verified path no worse than the input.
TEST(LocalOptimiser, AStopReachedEndsTheDescentsWithAVerifiedPath) {
  const planner_testing::TiltedPlatePath t = planner_testing::TiltedPlateThroughRotateSlot(2.0);
  const ConfigSpace space = ConfigSpace::FromScene(t.scene, t.options);
  const auto checker = collision::MakeBulletChecker(t.scene);
  const auto analyser = collision::MakePenetrationAnalyser(t.scene, *checker);
  std::vector<double> weights(2, 0.0);
  weights[t.tab] = 1.0;
  LocalOptimiserOptions options;
  options.stop = StopSignal(nullptr, StopSignal::Clock::now());
  const LocalOptimiserResult r =
      OptimisePlayLocally(*checker, space, t.path, *t.options.resolution, weights, analyser.get(), options);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.run_turns, 0);
  EXPECT_LE(r.objective_after, r.objective_before);
  EXPECT_GT(r.objective_after, t.needed - 0.05) << "no descent ran, so no turn back below the tilt's need";
  EXPECT_TRUE(VerifyPath(*checker, space, r.path, *t.options.resolution / 10).valid);
  EXPECT_NEAR(PlayObjective(r.path, weights), r.objective_after, 1e-12);
}

}  // namespace
}  // namespace nudge


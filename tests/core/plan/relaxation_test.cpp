// core/plan/relaxation.h: the erosions, the relaxed searches on a scene the thinner robots
// pass easily, and Plan() with PlannerOptions::relaxation: the path is the real search's,
// valid for the real robot, and the same for the same seed. Fixed seeds, iteration limits.

#include "core/plan/relaxation.h"

#include <atomic>

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/geometry/mesh_erosion.h"
#include "core/plan/planner.h"
#include "core/plan/search_tree.h"
#include "tests/core/planner_test_scenes.h"
#include "tests/core/sphere_checker.h"

namespace nudge {
namespace {

using planner_testing::At;
using planner_testing::BoxPart;
using planner_testing::CubeScene;
using planner_testing::ExpectValidPath;

// The cube [-1, 1]^3 through a square hole of half width 1.05 in a wall 1 thick (0.05 of
// clearance per side), from a corner of the bounds below to the opposite one above.
Scene HoleScene() {
  std::vector<Part> parts;
  parts.push_back(BoxPart("wall-px", {2.5, 6.0, 0.5}, {3.55, 0.0, 0.0}));
  parts.push_back(BoxPart("wall-nx", {2.5, 6.0, 0.5}, {-3.55, 0.0, 0.0}));
  parts.push_back(BoxPart("wall-py", {1.05, 2.5, 0.5}, {0.0, 3.55, 0.0}));
  parts.push_back(BoxPart("wall-ny", {1.05, 2.5, 0.5}, {0.0, -3.55, 0.0}));
  return CubeScene(At(2, 2, -4), At(-2, -2, 4), std::move(parts), {-3, -3, -5}, {3, 3, 5});
}

TEST(Relaxation, ErosionsStepDownFromAQuarterOfTwiceVolumeOverArea) {
  const std::vector<double> e = RelaxationErosions(TwiceVolumeOverArea(CubeScene(At(0, 0, 0), At(1, 0, 0), {}, {-5, -5, -5}, {5, 5, 5}).robot.mesh));
  ASSERT_EQ(e.size(), static_cast<std::size_t>(kRelaxationLevels));
  const double d0 = kFirstErosionShare * 2.0 / 3.0;  // the cube [-1, 1]^3: 2 V / A = 2 / 3
  for (int k = 0; k < kRelaxationLevels; ++k)
    EXPECT_NEAR(e[k], d0 * (kRelaxationLevels - k) / kRelaxationLevels, 1e-12) << k;
  EXPECT_TRUE(RelaxationErosions(TwiceVolumeOverArea(TriangleMesh{})).empty());
}

TEST(Relaxation, EveryRelaxedSearchSolvesTheHoleAndLeavesAGuideFromStartToGoal) {
  const Scene scene = HoleScene();
  const auto checker = collision::MakeBulletChecker(scene);
  PlannerOptions options;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  const Configuration start = space.AtRest(scene.robot.start), goal = space.AtRest(scene.robot.goal);
  const RelaxedGuide r = RunRelaxedSearches(scene, space, options, *checker, start, goal, DefaultRange(scene),
                                            DefaultResolution(scene), 1, {}, nullptr, StopCondition(0.0, std::nullopt));
  EXPECT_EQ(r.solved_levels, kRelaxationLevels);
  ASSERT_TRUE(r.guide.has_value());
  EXPECT_TRUE(SameConfiguration(r.guide->Points().front(), start));
  EXPECT_TRUE(SameConfiguration(r.guide->Points().back(), goal));
  EXPECT_GT(r.counters.collision_checks, 0u);
  // The last guide's deviation: two erosion steps, d0 / K * 2.
  EXPECT_NEAR(r.guide->PositionSigma(), 2.0 * kFirstErosionShare * (2.0 / 3.0) / kRelaxationLevels, 1e-12);
}

TEST(Relaxation, ACheckerThatCannotBuildAnotherLeavesNoGuide) {
  Scene scene = testing::SphereScene(1.0, {{{0, 0, 0}, 2.0}});
  scene.bounds.min = Eigen::Vector3d(-10, -10, -10);
  scene.bounds.max = Eigen::Vector3d(10, 10, 10);
  scene.robot.start.position = Eigen::Vector3d(-5, 0, 0);
  scene.robot.goal.position = Eigen::Vector3d(5, 0, 0);
  const testing::SphereChecker checker(scene, CheckerOptions{}, false);
  ASSERT_EQ(checker.ForScene(scene), nullptr);
  PlannerOptions options;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  const RelaxedGuide r = RunRelaxedSearches(scene, space, options, checker, space.AtRest(scene.robot.start),
                                            space.AtRest(scene.robot.goal), 1.0, 0.1, 1, {}, nullptr,
                                            StopCondition(0.0, std::nullopt));
  EXPECT_EQ(r.solved_levels, 0);
  EXPECT_FALSE(r.guide.has_value());
}

// A checker whose own stop is reached (the interrupt, or another thread's win) throws
// StopRequested from ForScene while it builds: the relaxed searches end there, with no guide,
// instead of letting it out of Plan (a planner thread would terminate the process).
TEST(Relaxation, AStoppedCheckerBuildEndsTheRelaxedSearchesWithoutThrowing) {
  const Scene scene = HoleScene();
  const auto checker = collision::MakeBulletChecker(scene);
  const std::atomic<bool> interrupted{true};
  checker->SetStop(StopSignal(&interrupted, std::nullopt));
  EXPECT_THROW(checker->ForScene(scene), StopRequested);
  PlannerOptions options;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  RelaxedGuide r;
  EXPECT_NO_THROW(r = RunRelaxedSearches(scene, space, options, *checker, space.AtRest(scene.robot.start),
                                         space.AtRest(scene.robot.goal), DefaultRange(scene),
                                         DefaultResolution(scene), 1, {}, nullptr, StopCondition(0.0, std::nullopt)));
  EXPECT_EQ(r.solved_levels, 0);
  EXPECT_FALSE(r.guide.has_value());
}

TEST(Relaxation, PlanReportsTheRealSearchsValidPathTheSameForTheSameSeed) {
  const Scene scene = HoleScene();
  const auto checker = collision::MakeBulletChecker(scene);
  PlannerOptions options;
  options.seed = 2;
  options.relaxation = true;
  const StopCondition stop(0.0, 20000);
  const PlanResult a = Plan(scene, options, *checker, stop);
  ASSERT_EQ(a.status, PlanStatus::kSolved);
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  ExpectValidPath(a.path, scene, space, *checker, DefaultResolution(scene));
  const PlanResult b = Plan(scene, options, *checker, stop);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_TRUE(SameConfiguration(a.path[i], b.path[i])) << i;
  EXPECT_EQ(a.counters.collision_checks, b.counters.collision_checks);
  // The relaxed searches' checks are counted with the real search's.
  options.relaxation = false;
  const PlanResult plain = Plan(scene, options, *checker, stop);
  ASSERT_EQ(plain.status, PlanStatus::kSolved);
  EXPECT_NE(a.counters.collision_checks, plain.counters.collision_checks);
}

}  // namespace
}  // namespace nudge

// One tree search (core/plan/rrt_planner.h) on small box scenes with the Bullet checker: the
// gate scene (tests/core/planner_test_scenes.h) needs its tab moved by at least 0.1.

#include "core/plan/rrt_planner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>

#include "collision/make_checker.h"
#include "core/plan/path_guide.h"
#include "core/plan/planner.h"
#include "core/plan/retraction.h"
#include "tests/core/channel_scene.h"
#include "tests/core/planner_test_scenes.h"

namespace nudge {
namespace {

using planner_testing::At;
using planner_testing::CubeScene;
using planner_testing::ExpectValidPath;
using planner_testing::GateScene;
using planner_testing::MaxDisplacement;

constexpr std::uint64_t kBudget = 20000;  // iterations; the gate takes a few hundred

struct Search {
  Search(const Scene& s, const PlannerOptions& o)
      : scene(s), options(o), space(ConfigSpace::FromScene(s, o)),
        checker(collision::MakeBulletChecker(s)),
        resolution(o.resolution.value_or(DefaultResolution(s))),
        range(o.range.value_or(DefaultRange(s))) {}

  SearchOutcome Run(std::uint64_t seed, std::uint64_t iterations = kBudget,
                    const std::atomic<bool>* cancel = nullptr, const SearchObserver& observer = {}) {
    planner = std::make_unique<RrtPlanner>(space, options, *checker, space.AtRest(scene.robot.start),
                                           space.AtRest(scene.robot.goal), range, resolution, seed,
                                           tuning);
    const StopCondition stop(0.0, iterations);
    return planner->Run(stop.WithCancel(cancel), observer);
  }

  Scene scene;
  PlannerOptions options;
  ConfigSpace space;
  std::unique_ptr<CollisionChecker> checker;
  double resolution, range;
  SearchTuning tuning;
  std::unique_ptr<RrtPlanner> planner;
};

PlannerOptions Variant(ExtendKind extend, bool bidirectional) {
  PlannerOptions o;
  o.extend = extend;
  o.bidirectional = bidirectional;
  return o;
}

TEST(RrtPlannerTest, AGoalWithinRangeIsReachedBeforeTheFirstShot) {
  const Scene scene = CubeScene(At(0, 0, 0), At(1, 0.5, 0), {}, {-5, -5, -5}, {5, 5, 5});
  for (const bool bidirectional : {false, true}) {
    Search s(scene, Variant(ExtendKind::kManhattanWithRobot, bidirectional));
    const SearchOutcome out = s.Run(1);
    ASSERT_EQ(out.status, PlanStatus::kSolved);
    EXPECT_EQ(out.counters.iterations, 0u);
    ASSERT_EQ(out.path.size(), 2u);
    EXPECT_TRUE(SameConfiguration(out.path[0], s.space.AtRest(scene.robot.start)));
    EXPECT_TRUE(SameConfiguration(out.path[1], s.space.AtRest(scene.robot.goal)));
  }
}

// SearchTuning::goal_connect: in free space the start connects to a goal five ranges away
// before the first shot (greedy extend steps, then the final jump to G); without it the
// goal is reached only through shots.
TEST(RrtPlannerTest, GoalConnectReachesAFreeGoalBeforeTheFirstShot) {
  const Scene scene = CubeScene(At(0, 0, 0), At(10, 0, 0), {}, {-1, -1, -1}, {11, 1, 1});
  PlannerOptions o;
  o.range = 2.0;
  Search tuned(scene, o);
  const SearchOutcome a = tuned.Run(1);
  ASSERT_EQ(a.status, PlanStatus::kSolved);
  EXPECT_EQ(a.counters.iterations, 0u);
  ASSERT_EQ(a.path.size(), 6u);  // x = 0, 2, 4, 6, 8, 10
  for (std::size_t i = 0; i < a.path.size(); ++i)
    EXPECT_NEAR(a.path[i].robot.position.x(), 2.0 * static_cast<double>(i), 1e-12);

  o.bidirectional = false;  // the paper's one tree (auto grows two: no part is active)
  Search paper(scene, o);
  paper.tuning = SearchTuning::Paper();
  const SearchOutcome b = paper.Run(1);
  ASSERT_EQ(b.status, PlanStatus::kSolved);
  EXPECT_GT(b.counters.iterations, 0u);
  ExpectValidPath(b.path, scene, paper.space, *paper.checker, paper.resolution);
}

// Every extend kind, both interpolations, one tree and two: the gate is crossed, every
// segment re-checked in path order is free, and the tab moved at least its minimal 0.1.
TEST(RrtPlannerTest, EveryVariantCrossesTheGateWithAValidPath) {
  const Scene scene = GateScene();
  for (const ExtendKind extend :
       {ExtendKind::kStandard, ExtendKind::kManhattan, ExtendKind::kManhattanWithRobot})
    for (const ObstacleInterpolation interpolation :
         {ObstacleInterpolation::kTeleport, ObstacleInterpolation::kLinear})
      for (const bool bidirectional : {false, true})
        for (const bool paper : {false, true}) {
        PlannerOptions o = Variant(extend, bidirectional);
        o.interpolation = interpolation;
        SCOPED_TRACE(ToString(extend) + " " + ToString(interpolation) +
                     (bidirectional ? " bidirectional" : "") + (paper ? " paper" : " tuned"));
        Search s(scene, o);
        if (paper) s.tuning = SearchTuning::Paper();
        const SearchOutcome out = s.Run(7);
        ASSERT_EQ(out.status, PlanStatus::kSolved);
        ExpectValidPath(out.path, scene, s.space, *s.checker, s.resolution);
        EXPECT_TRUE(SameConfiguration(out.path.back(), s.space.AtRest(scene.robot.goal)));
        EXPECT_GE(MaxDisplacement(out.path, 0), 0.1 - 1e-9);
        // Counters: nodes of the trees, a collision query per motion at least.
        std::uint64_t nodes = 0;
        for (const SearchTree& t : s.planner->Trees()) nodes += t.Size();
        EXPECT_EQ(out.counters.nodes, nodes);
        EXPECT_GE(out.counters.collision_checks, out.counters.motion_checks);
        EXPECT_GT(out.counters.motion_checks, 0u);
        EXPECT_LE(out.counters.iterations, kBudget);
      }
}

// PlannerOptions::retraction (core/plan/retraction.h) in one tree and in both: the walks'
// edges are part of valid paths (every segment free in path order, the goal tree's run
// backwards), and the walk is really wired in (the search differs from the one without it).
TEST(RrtPlannerTest, RetractionWalksGiveValidPathsInOneTreeAndInBoth) {
  const Scene scene = GateScene();
  for (const bool bidirectional : {false, true}) {
    SCOPED_TRACE(bidirectional ? "bidirectional" : "one tree");
    PlannerOptions o = Variant(ExtendKind::kManhattanWithRobot, bidirectional);
    Search plain(scene, o);
    const SearchOutcome without = plain.Run(7);
    o.retraction = true;
    Search s(scene, o);
    TuneRetraction(s.tuning, scene.robot.mesh);
    const SearchOutcome out = s.Run(7);
    ASSERT_EQ(out.status, PlanStatus::kSolved);
    ExpectValidPath(out.path, scene, s.space, *s.checker, s.resolution);
    EXPECT_TRUE(SameConfiguration(out.path.back(), s.space.AtRest(scene.robot.goal)));
    EXPECT_NE(out.counters.collision_checks, without.counters.collision_checks);
  }
}

// PlannerOptions::balance_trees (core/plan/tree_balance.h): the balanced bidirectional search
// gives a valid path through the gate, and it is wired in (the search differs from the trees
// grown in turn).
TEST(RrtPlannerTest, BalancedTreesGiveAValidPath) {
  const Scene scene = GateScene();
  PlannerOptions o = Variant(ExtendKind::kManhattanWithRobot, true);
  Search in_turn(scene, o);
  const SearchOutcome without = in_turn.Run(7);
  o.balance_trees = true;
  Search s(scene, o);
  const SearchOutcome out = s.Run(7);
  ASSERT_EQ(out.status, PlanStatus::kSolved);
  ExpectValidPath(out.path, scene, s.space, *s.checker, s.resolution);
  EXPECT_TRUE(SameConfiguration(out.path.front(), s.space.AtRest(scene.robot.start)));
  EXPECT_TRUE(SameConfiguration(out.path.back(), s.space.AtRest(scene.robot.goal)));
  EXPECT_NE(out.counters.collision_checks, without.counters.collision_checks);
}

TEST(RrtPlannerTest, TheNaiveAugmentedRrtCrossesTheGate) {
  const Scene scene = GateScene();
  Search s(scene, PlannerOptions::NaiveAugmentedRrt());
  const SearchOutcome out = s.Run(3);
  ASSERT_EQ(out.status, PlanStatus::kSolved);
  ExpectValidPath(out.path, scene, s.space, *s.checker, s.resolution);
  EXPECT_GE(MaxDisplacement(out.path, 0), 0.1 - 1e-9);
}

// The goal tree's edges are traversed child -> parent: with teleportation the path passes
// through via configurations, and every segment in path order is free (checked above);
// here: the path really uses the goal tree and its vias keep the child's offsets.
TEST(RrtPlannerTest, BidirectionalPathsRunTheGoalTreeBackwardsThroughVias) {
  const Scene scene = GateScene();
  int paths_with_vias = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Search s(scene, Variant(ExtendKind::kManhattanWithRobot, true));
    const SearchOutcome out = s.Run(seed);
    ASSERT_EQ(out.status, PlanStatus::kSolved) << "seed " << seed;
    ExpectValidPath(out.path, scene, s.space, *s.checker, s.resolution);
    ASSERT_EQ(s.planner->Trees().size(), 2u);
    EXPECT_GT(s.planner->Trees()[1].Size(), 1u) << "the goal tree grew";
    // A via: the robot stands still while the offsets change, right after a sweep.
    for (std::size_t i = 1; i + 1 < out.path.size(); ++i)
      if (SameRobotPose(out.path[i], out.path[i + 1]) && out.path[i].offsets != out.path[i + 1].offsets &&
          !SameRobotPose(out.path[i - 1], out.path[i]))
        ++paths_with_vias;
  }
  EXPECT_GT(paths_with_vias, 0);
}

TEST(RrtPlannerTest, TheSameSeedGivesTheSamePath) {
  const Scene scene = GateScene();
  for (const bool bidirectional : {false, true}) {
    Search a(scene, Variant(ExtendKind::kManhattanWithRobot, bidirectional));
    Search b(scene, Variant(ExtendKind::kManhattanWithRobot, bidirectional));
    const SearchOutcome x = a.Run(11), y = b.Run(11);
    ASSERT_EQ(x.status, PlanStatus::kSolved);
    ASSERT_EQ(y.status, PlanStatus::kSolved);
    ASSERT_EQ(x.path.size(), y.path.size());
    for (std::size_t i = 0; i < x.path.size(); ++i) EXPECT_TRUE(SameConfiguration(x.path[i], y.path[i])) << i;
    EXPECT_EQ(x.counters.iterations, y.counters.iterations);
    EXPECT_EQ(x.counters.nodes, y.counters.nodes);
    // Another seed searches differently.
    Search c(scene, Variant(ExtendKind::kManhattanWithRobot, bidirectional));
    const SearchOutcome z = c.Run(12);
    ASSERT_EQ(z.status, PlanStatus::kSolved);
    EXPECT_FALSE(z.counters.iterations == x.counters.iterations && z.path.size() == x.path.size() &&
                 SameConfiguration(z.path[1], x.path[1]));
  }
}

// A tab of play 0.05 cannot clear the cube (it needs 0.1): the search runs until stopped.
TEST(RrtPlannerTest, StopsByIterationsNodesInterruptAndCancel) {
  const Scene scene = GateScene(0.05);
  PlannerOptions o;
  {
    Search s(scene, o);
    const SearchOutcome out = s.Run(1, 300);
    EXPECT_EQ(out.status, PlanStatus::kTimeout);
    EXPECT_EQ(out.counters.iterations, 300u);
    EXPECT_TRUE(out.path.empty());
  }
  {
    PlannerOptions limited = o;
    limited.max_iterations = 120;
    Search s(scene, limited);
    EXPECT_EQ(s.Run(1, 300).counters.iterations, 120u);
  }
  {
    Search s(scene, o);
    s.planner = std::make_unique<RrtPlanner>(s.space, o, *s.checker, s.space.AtRest(scene.robot.start),
                                             s.space.AtRest(scene.robot.goal), s.range, s.resolution, 1);
    const StopCondition stop(0.0, std::nullopt, 50);
    const SearchOutcome out = s.planner->Run(stop);
    EXPECT_EQ(out.status, PlanStatus::kNodeLimit);
    EXPECT_GE(out.counters.nodes, 50u);
  }
  {
    std::atomic<bool> interrupt{true};
    Search s(scene, o);
    s.planner = std::make_unique<RrtPlanner>(s.space, o, *s.checker, s.space.AtRest(scene.robot.start),
                                             s.space.AtRest(scene.robot.goal), s.range, s.resolution, 1);
    const StopCondition stop(StopSignal(&interrupt, std::nullopt), std::nullopt);
    EXPECT_EQ(s.planner->Run(stop).status, PlanStatus::kInterrupted);
  }
  {
    std::atomic<bool> cancel{false};
    Search s(scene, o);
    std::uint64_t seen = 0;
    const SearchOutcome out = s.Run(1, 1000, &cancel, [&](const SearchSnapshot& snap) {
      EXPECT_EQ(snap.iterations, seen + 1);
      seen = snap.iterations;
      EXPECT_GE(snap.nodes, 1u);
      EXPECT_GT(snap.distance_to_goal, 0.0);
      if (snap.iterations == 40) cancel = true;
    });
    EXPECT_EQ(out.status, PlanStatus::kInterrupted);
    EXPECT_EQ(out.counters.iterations, 40u);
  }
}

// RrtPlanner::SetGuide: before the first shot the tree grows along the guide's points while
// each edge is free, one short motion per point, and looks at the stop every 64 points (a
// motion of a few poses never polls the checker's). Free space, a guide of 800 points away
// from a goal out of reach (one tree, no goal connect): without a stop the tree takes every
// point; stopped at 10 nodes it ends at the first look, 64 points in. PlannerOptions::
// max_iterations = 0 ends both searches after the guide, before the first shot.
TEST(RrtPlannerTest, GrowingAlongAGuideEndsAtTheStop) {
  const Scene scene = CubeScene(At(0, 0, 0), At(10, 0, 0), {}, {-12, -12, -12}, {12, 12, 12});
  PlannerOptions o;
  o.bidirectional = false;
  o.range = 1.0;
  o.max_iterations = 0;  // the search ends after the guide (PlannerOptions' limit, not the stop's)
  Search s(scene, o);
  s.tuning.goal_connect = false;
  const Configuration start = s.space.AtRest(scene.robot.start);
  const Configuration away = s.space.AtRest(At(0, -8, 0));
  const PathGuide guide(s.space, {start, away}, /*position_sigma=*/0.01, /*angle_sigma=*/0.01);
  ASSERT_GE(guide.PointCount(), 800u);
  for (const bool stopped : {false, true}) {
    SCOPED_TRACE(stopped ? "stopped at 10 nodes" : "no stop");
    s.planner = std::make_unique<RrtPlanner>(s.space, o, *s.checker, start, s.space.AtRest(scene.robot.goal),
                                             s.range, s.resolution, 1, s.tuning);
    s.planner->SetGuide(&guide, 0.5);
    const StopCondition stop(0.0, std::nullopt, stopped ? std::optional<std::uint64_t>(10) : std::nullopt);
    const SearchOutcome out = s.planner->Run(stop);
    ASSERT_EQ(out.status, stopped ? PlanStatus::kNodeLimit : PlanStatus::kTimeout);
    EXPECT_EQ(out.counters.iterations, 0u);
    EXPECT_EQ(s.planner->Trees()[0].Size(), stopped ? 64u : guide.PointCount());
  }
}

// A search that cannot succeed (the bend channel with pin-b's play below its minimal 0.75,
// tests/core/channel_scene.h), at the planner's defaults: goal-connect ends at its first
// step that gets the robot no closer to the goal, so the tree grows by a few nodes an
// iteration. Before, a slide beside the block and a step back repeated up to 256 times
// from every new node: 280 nodes and 1,000 motion checks an iteration.
TEST(RrtPlannerTest, GoalConnectInAFailingSearchStopsWhereItGetsNoCloser) {
  Scene scene = testing::BendChannelScene();
  for (Part& p : scene.parts)
    if (p.name == "pin-b") p.play = 0.7;
  PlannerOptions o;
  o.seed = 1;
  o.resolution = DefaultResolution(scene);
  o.range = DefaultRange(scene);
  const auto checker = collision::MakeBulletChecker(scene);
  constexpr std::uint64_t kIterations = 300;
  const StopCondition stop(0.0, kIterations);
  const PlanResult r = Plan(scene, o, *checker, stop);
  ASSERT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.counters.iterations, kIterations);
  std::printf("  failing bend channel: %llu nodes, %llu motion checks in %llu iterations\n",
              static_cast<unsigned long long>(r.counters.nodes),
              static_cast<unsigned long long>(r.counters.motion_checks),
              static_cast<unsigned long long>(r.counters.iterations));
  EXPECT_LE(r.counters.nodes, 20 * kIterations);
  EXPECT_LE(r.counters.motion_checks, 60 * kIterations);
}

}  // namespace
}  // namespace nudge

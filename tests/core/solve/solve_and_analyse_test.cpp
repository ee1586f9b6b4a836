// The one plan -> post-process -> depth post-pass -> report sequence (core/solve/solve_and_analyse.h)
// against the same steps called one by one, on pins-1 (fixed seed, iteration-bounded, so
// both runs are the same run); which paths get the depth pass; an interrupt before the
// pass is said.

#include "core/solve/solve_and_analyse.h"

#include <atomic>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/path/path_postprocess.h"
#include "core/path/path_verifier.h"
#include "core/scene/scene_file.h"
#include "tests/core/planner_test_scenes.h"
#include "tests/support/judged_path.h"

namespace nudge {
namespace {

struct Fixture {
  Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "pins-1" / "scene.yaml");
  PlannerOptions options;
  std::unique_ptr<CollisionChecker> checker;
  std::unique_ptr<PenetrationDepthAnalyser> analyser;
  Fixture() {
    options.seed = 3;
    options.resolution = DefaultResolution(scene);
    options.range = DefaultRange(scene);
    options.time_limit_s = 600.0;  // never reached: the iteration limit stops the search
    options.max_iterations = 20000;
    checker = collision::MakeBulletChecker(scene);
    analyser = collision::MakePenetrationAnalyser(scene, *checker);
  }
  StopCondition Stop(const std::atomic<bool>* interrupt = nullptr) const {
    return StopCondition(StopSignal::After(options.time_limit_s, interrupt), options.max_iterations);
  }
  PlanReport Report(PlanStages stages) const { return MakePlanReport(scene, options, "bullet", std::move(stages)); }
};

TEST(SolveAndAnalyse, IsThePlanPostProcessReportAndDepthSequence) {
  Fixture f;
  std::vector<std::string> steps;
  SolveSettings settings;
  settings.depth_pass = DepthPass::kReportedPath;
  settings.analyser = [&f]() { return f.analyser.get(); };
  settings.on_step = [&steps](const std::string& s) { steps.push_back(s); };
  const PlanStages outcome = SolveAndAnalyse(f.scene, f.options, *f.checker, f.Stop(), settings);
  ASSERT_EQ(outcome.search.status, PlanStatus::kSolved);
  const PlanReport r = f.Report(outcome);
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  ASSERT_TRUE(r.postprocess.has_value());
  EXPECT_TRUE(r.postprocess->Verified());
  judge::ExpectJudgedFree(r.path, f.scene, f.options.interpolation, *f.options.resolution, f.checker->ContactTolerance());
  EXPECT_EQ(steps.size(), 2u);

  // The same steps one by one give the same path, displacements and depths.
  const StopCondition stop = f.Stop();
  const PlanResult result = Plan(f.scene, f.options, *f.checker, stop);
  ASSERT_EQ(result.status, PlanStatus::kSolved);
  const ConfigSpace space = ConfigSpace::FromScene(f.scene, f.options);
  PostProcessOptions post_options;
  post_options.stop = stop.Signal();
  PostProcessResult post =
      PostProcessPath(*f.checker, space, f.scene, result.path, *f.options.resolution, result.seed, post_options);
  const PlanReport manual = f.Report(PlanStages{result, std::move(post)});
  ASSERT_EQ(manual.path.size(), r.path.size());
  for (std::size_t j = 0; j < r.path.size(); ++j) {
    EXPECT_EQ(manual.path[j].robot.position, r.path[j].robot.position) << j;
    EXPECT_EQ(manual.path[j].offsets, r.path[j].offsets) << j;
  }
  ASSERT_EQ(manual.parts.size(), r.parts.size());
  EXPECT_EQ(manual.parts[0].max_displacement, r.parts[0].max_displacement);
  EXPECT_EQ(r.collision_backend, "bullet");

  ASSERT_TRUE(r.penetration.has_value());
  const PathPenetration pass = AnalysePathPenetration(*f.analyser, f.scene, manual.path, f.options.interpolation,
                                                      *f.options.resolution, f.checker->ContactTolerance());
  ASSERT_EQ(r.penetration->parts.size(), 1u);
  EXPECT_EQ(r.penetration->samples, pass.samples);
  EXPECT_EQ(r.penetration->parts[0].max_lower, pass.parts[0].max_lower);
  // pin-1 needs 0.5 at least wherever the block passes it: PD <= used <= play.
  EXPECT_GE(r.penetration->parts[0].max_lower, 0.5 - *f.options.resolution);
  EXPECT_TRUE(r.penetration->parts[0].bound_holds);
  EXPECT_FALSE(outcome.depth_pass_interrupted);
}

TEST(SolveAndAnalyse, DepthPassOnlyWhereAsked) {
  Fixture f;
  int asked = 0;
  SolveSettings settings;
  settings.analyser = [&]() {
    ++asked;
    return f.analyser.get();
  };
  settings.depth_pass = DepthPass::kOff;
  EXPECT_FALSE(SolveAndAnalyse(f.scene, f.options, *f.checker, f.Stop(), settings).penetration);
  EXPECT_EQ(asked, 0);
  // A null analyser skips the pass without calling it interrupted.
  settings.depth_pass = DepthPass::kVerifiedPath;
  settings.analyser = [&]() -> PenetrationDepthAnalyser* {
    ++asked;
    return nullptr;
  };
  const PlanStages none = SolveAndAnalyse(f.scene, f.options, *f.checker, f.Stop(), settings);
  EXPECT_EQ(ReportStatus(none), PlanStatus::kSolved);
  EXPECT_FALSE(none.penetration);
  EXPECT_FALSE(none.depth_pass_interrupted);
  // Asked by the zeroing (pin-1 must move, so it is still moved after the minimisation)
  // and by the pass.
  EXPECT_EQ(asked, 2);
}

TEST(SolveAndAnalyse, InterruptBeforeTheDepthPassIsSaid) {
  Fixture f;
  std::atomic<bool> stop{false};
  SolveSettings settings;
  settings.depth_pass = DepthPass::kVerifiedPath;
  // Ctrl-C while the analyser is built for the pass (after the search and the
  // post-processing, whose zeroing asks for it too).
  bool in_pass = false;
  settings.on_step = [&](const std::string& step) { in_pass = step.find("penetration depth") != std::string::npos; };
  settings.analyser = [&]() {
    if (in_pass) stop = true;
    return f.analyser.get();
  };
  const PlanStages outcome = SolveAndAnalyse(f.scene, f.options, *f.checker, f.Stop(&stop), settings);
  EXPECT_EQ(ReportStatus(outcome), PlanStatus::kSolved);
  EXPECT_FALSE(outcome.penetration);
  EXPECT_TRUE(outcome.depth_pass_interrupted);
}

}  // namespace
}  // namespace nudge

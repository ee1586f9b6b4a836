// The automated decreasing-play procedure (core/solve/min_play_search.h, with
// core/solve/play_level.h, core/solve/part_necessity.h and core/analysis/local_optimiser.h) against the bundled
// scenes' hand-derived minimal plays and necessity (their READMEs' "Expected outcome"
// tables). Fixed seeds and iteration budgets; the time limits are far above what the
// budgets take, so the clock never decides.

#include "core/solve/min_play_search.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/scene/scene_loader.h"
#include "core/space/config_space.h"
#include "core/analysis/local_optimiser.h"
#include "core/path/path_verifier.h"
#include "core/plan/planner.h"
#include "core/scene/scene_file.h"
#include "tests/core/box_scenes.h"
#include "tests/core/channel_scene.h"
#include "tests/core/planner_test_scenes.h"
#include "tests/core/removal_test_scenes.h"
#include "tests/support/judged_path.h"

namespace nudge {
namespace {

CheckerFactory Bullet() {
  return [](const Scene& s) { return collision::MakeChecker(s, collision::Backend::kBullet); };
}

struct MinPlayCase {
  const char* scene;
  bool bidirectional;
  std::uint64_t iterations;  ///< per trial
};

MinPlaySettings Settings(std::uint64_t iterations) {
  MinPlaySettings s;
  s.level.trials = 2;
  s.level.trial_time_s = 600.0;  // never reached: the iteration budget stops each trial
  s.level.trial_iterations = iterations;
  s.precision = 0.05;
  s.precision_floor = 0.0;
  return s;
}

PlannerOptions Options(const Scene& scene, bool bidirectional) {
  PlannerOptions o;
  o.seed = 1;
  o.bidirectional = bidirectional;
  o.resolution = DefaultResolution(scene);
  o.range = DefaultRange(scene);
  return o;
}

/// The bracket a converged search stops at is as wide as it says: hi - lo <= precision x
/// hi (the floor is 0 in these settings), lo the largest failed level or the proven bound.
void ExpectBracketWithinPrecision(const PlaySearch& s, const MinPlaySettings& settings) {
  SCOPED_TRACE(s.name + " bracket");
  ASSERT_EQ(settings.precision_floor, 0.0);
  if (!s.converged || !s.min_play || *s.min_play == 0.0) return;
  const double lo = std::max(s.largest_failed.value_or(0.0), s.proven_lower_bound.value_or(0.0));
  EXPECT_LE(*s.min_play - lo, settings.precision * *s.min_play * (1.0 + 1e-12))
      << "min play " << *s.min_play << ", largest failed " << lo;
  EXPECT_LE(s.precision, settings.precision * *s.min_play * (1.0 + 1e-12));
}

class MinPlayBundled : public ::testing::TestWithParam<MinPlayCase> {};

TEST_P(MinPlayBundled, PerPartMinimalPlayAndNecessityAsTheReadmeSays) {
  const MinPlayCase& c = GetParam();
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / c.scene / "scene.yaml");
  const auto expected = planner_testing::ReadExpectedOutcome(planner_testing::ModelsDir() / c.scene / "README.md");
  MinPlaySettings settings = Settings(c.iterations);
  settings.common = false;
  const auto checker = collision::MakeBulletChecker(scene);
  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, c.bidirectional), Bullet(), settings, analyser.get());
  ASSERT_EQ(r.parts.size(), expected.size());
  for (std::size_t q = 0; q < r.parts.size(); ++q) {
    const PlaySearch& s = r.parts[q];
    SCOPED_TRACE(s.name);
    const planner_testing::ExpectedPart* truth = nullptr;
    for (const auto& e : expected)
      if (e.name == s.name) truth = &e;
    ASSERT_NE(truth, nullptr);
    ASSERT_TRUE(s.necessity.has_value());
    EXPECT_EQ(s.necessity->needed, truth->must_move);
    ASSERT_TRUE(s.min_play.has_value());
    std::printf("  %s %s: min play %.4f (truth %.4f, from %s), largest failed %s, %zu levels, %.2f s\n", c.scene,
                s.name.c_str(), *s.min_play, truth->minimal_play, s.best_source.c_str(),
                s.largest_failed ? std::to_string(*s.largest_failed).c_str() : "none", s.levels.size(), s.time_s);
    if (truth->must_move) {
      EXPECT_EQ(s.necessity->trials, settings.level.trials) << "a needed verdict had every trial";
      EXPECT_EQ(s.necessity->successes, 0);
      // The verdict's evidence is a level that failed in every trial: level 0 itself, or
      // the bisection's largest failed level (a path with the part fixed would be one there).
      // (level 0 when the bisection's first level succeeded: the necessity test proper ran
      // then, before the rest of the bisection).
      ASSERT_TRUE(s.largest_failed.has_value());
      EXPECT_LE(s.necessity->tested_play, *s.largest_failed);
      bool evidence_level = false;
      for (const LevelRecord& l : s.levels)
        if (l.level == s.necessity->tested_play && l.successes == 0 && l.trials == settings.level.trials)
          evidence_level = true;
      EXPECT_TRUE(evidence_level);
      EXPECT_LE(*s.min_play, 1.05 * truth->minimal_play);
      // Below the infimum no path exists; discrete checking could only let a path through
      // by missing a contact between checked poses.
      EXPECT_GE(*s.min_play, 0.98 * truth->minimal_play);
      ASSERT_TRUE(s.largest_failed.has_value());
      EXPECT_LT(*s.largest_failed, *s.min_play);
      // The best path is real: verified at the finer resolution, with the part's
      // displacement the reported minimal play.
      const ConfigSpace space = ConfigSpace::FromScene(s.best_scene, Options(scene, c.bidirectional));
      const auto best_checker = collision::MakeBulletChecker(s.best_scene);
      EXPECT_TRUE(VerifyPath(*best_checker, space, s.best_path, DefaultResolution(scene) / 10).valid);
      judge::ExpectJudgedFree(s.best_path, s.best_scene, space.InterpolationMode(), DefaultResolution(scene),
                              best_checker->ContactTolerance());
      EXPECT_NEAR(PlayObjective(s.best_path, [&] {
                    std::vector<double> w(r.plays.size(), 0.0);
                    w[q] = 1.0;
                    return w;
                  }()),
                  *s.min_play, 1e-12);
    } else {
      EXPECT_EQ(*s.min_play, 0.0);
      EXPECT_EQ(s.best_source, "necessity_test");
      // A trial with the part fixed found a path, or an earlier path along which the part
      // never moved passed the verification with it fixed.
      EXPECT_TRUE(s.necessity->successes >= 1 || (s.necessity->from_earlier_path && s.necessity->trials == 0));
    }
    ExpectBracketWithinPrecision(s, settings);
  }
}

// fig1-screws is checked against its README (screw-B's minimal play and needed verdict with
// its evidence, screw-A not needed) by MinPlayCommand.Fig1ScrewsAsTheReadmeSays
// (tests/tools/min_play_command_test.cpp): the whole `nudge min-play` with these budgets
// (seed 1, 4000 iterations, 2 trials, 5 %), the per-part search included; not again here.
INSTANTIATE_TEST_SUITE_P(Models, MinPlayBundled,
                         ::testing::Values(MinPlayCase{"slot-tab", true, 4000},
                                           MinPlayCase{"pins-1", false, 4000},
                                           MinPlayCase{"pins-2", false, 4000}),
                         [](const auto& info) {
                           std::string n = info.param.scene;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

// The bend channel (tests/core/channel_scene.h): a search-needed scene (the straight line from
// start to goal runs through its walls) with two needed pins and two decoys. Every part's
// answer within 5 % of the hand-derived truth, needed / not needed right, and every
// converged bracket as wide as it says.
TEST(MinPlaySearch, BendChannelPerPartAnswersAndBrackets) {
  const Scene scene = testing::BendChannelScene();
  // At the planner's defaults, the axis slides (slide_when_blocked) on: 1,000 iterations a
  // trial (about 1 s of CPU in all). Without the slides 8,000 found no path for pin-a and
  // 12,000 took 12 s; with them, before goal-connect stopped at its first step that got no
  // closer, 2,000 took 31 s (a failing level grew 280 nodes an iteration).
  MinPlaySettings settings = Settings(1000);
  const auto checker = collision::MakeBulletChecker(scene);
  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, false), Bullet(), settings, analyser.get());
  ASSERT_EQ(r.parts.size(), testing::kBendChannelTruth.size());
  for (std::size_t q = 0; q < r.parts.size(); ++q) {
    const PlaySearch& s = r.parts[q];
    const testing::ChannelTruth& truth = testing::kBendChannelTruth[q];
    SCOPED_TRACE(s.name);
    ASSERT_EQ(s.name, truth.part);
    ASSERT_TRUE(s.necessity.has_value());
    EXPECT_EQ(s.necessity->needed, truth.needed);
    ASSERT_TRUE(s.min_play.has_value());
    std::printf("  bend-channel %s: min play %.4f (truth %.4f, from %s), largest failed %s, %zu levels, %.2f s\n",
                s.name.c_str(), *s.min_play, truth.minimal_play, s.best_source.c_str(),
                s.largest_failed ? std::to_string(*s.largest_failed).c_str() : "none", s.levels.size(), s.time_s);
    if (truth.needed) {
      EXPECT_LE(*s.min_play, 1.05 * truth.minimal_play);
      EXPECT_GE(*s.min_play, 0.98 * truth.minimal_play);
      EXPECT_TRUE(s.converged);
    } else {
      EXPECT_EQ(*s.min_play, 0.0);
      // A decoy costs no bisection: at most the one level of its necessity test.
      int planned = 0;
      for (const LevelRecord& l : s.levels) planned += l.reused ? 0 : 1;
      EXPECT_LE(planned, 1);
    }
    ExpectBracketWithinPrecision(s, settings);
  }
}

// Without the verdict from a failed level, the necessity test proper runs after the
// bisection: level 0 with pin-1 fixed, every trial failing (pins-1's pin needs 0.5).
TEST(MinPlaySearch, NecessityTestProperWhenNotInferred) {
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "pins-1" / "scene.yaml");
  MinPlaySettings settings = Settings(4000);
  settings.common = false;
  settings.necessity_from_failed_level = false;
  const auto checker = collision::MakeBulletChecker(scene);
  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, false), Bullet(), settings, analyser.get());
  ASSERT_EQ(r.parts.size(), 1u);
  const PlaySearch& s = r.parts[0];
  ASSERT_TRUE(s.necessity.has_value());
  EXPECT_TRUE(s.necessity->needed);
  EXPECT_EQ(s.necessity->tested_play, 0.0);
  EXPECT_EQ(s.necessity->trials, settings.level.trials);
  bool fixed_level = false;
  for (const LevelRecord& l : s.levels)
    if (l.level == 0.0 && l.successes == 0 && l.trials == settings.level.trials) fixed_level = true;
  EXPECT_TRUE(fixed_level) << "the necessity test proper: level 0, every trial failed";
  ASSERT_TRUE(s.min_play.has_value());
  EXPECT_LE(*s.min_play, 1.05 * 0.5);
  ASSERT_TRUE(s.largest_failed.has_value());
  EXPECT_LT(*s.largest_failed, *s.min_play);
}

// A tab the robot penetrates at its start pose: robot [-1, 1]^3 at the origin, tab
// x in [0.5, 3] (play 2), goal 10 away on -x. The tab must move exactly the 0.5 of the
// overlap along +x at the start and never again, so its minimal play is 0.5 and, with the
// tab fixed, the start itself is in collision. The exact depth there is a proven lower
// bound: the bracket closes on it without a failed level, and "needed" is a proof.
TEST(MinPlaySearch, DepthAtTheStartIsAProvenLowerBound) {
  Scene scene = testing::BoxScene({1, 1, 1}, {testing::BoxPart("tab", {0.5, -3, -3}, {3, 3, 3}, 2.0)},
                                  {-11, -0.5, -0.5}, {0.5, 0.5, 0.5});
  scene.robot.start.position = Eigen::Vector3d(0, 0, 0);
  scene.robot.goal.position = Eigen::Vector3d(-10, 0, 0);
  MinPlaySettings settings = Settings(4000);
  settings.precision_floor = DefaultResolution(scene);
  const auto checker = collision::MakeBulletChecker(scene);
  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, false), Bullet(), settings, analyser.get());
  ASSERT_EQ(r.parts.size(), 1u);
  const PlaySearch& s = r.parts[0];
  ASSERT_TRUE(s.proven_lower_bound.has_value());
  EXPECT_NEAR(*s.proven_lower_bound, 0.5, 1e-6);
  ASSERT_TRUE(s.necessity.has_value());
  EXPECT_TRUE(s.necessity->needed);
  EXPECT_TRUE(s.necessity->proven);
  EXPECT_EQ(s.necessity->trials, 0);
  ASSERT_TRUE(s.min_play.has_value());
  EXPECT_GE(*s.min_play, 0.5);
  EXPECT_LE(*s.min_play, 0.5 * 1.05);
  EXPECT_TRUE(s.converged);
  std::printf("  tab: min play %.4f from %s, %zu levels, common %.4f\n", *s.min_play, s.best_source.c_str(),
              s.levels.size(), r.common && r.common->min_play ? *r.common->min_play : -1.0);
  for (const LevelRecord& l : s.levels) EXPECT_GT(l.level, 0.0) << "no level 0 was planned";
  // The common scale: 0.5 of the play 2.
  ASSERT_TRUE(r.common.has_value());
  ASSERT_TRUE(r.common->proven_lower_bound.has_value());
  EXPECT_NEAR(*r.common->proven_lower_bound, 0.25, 1e-6);
  ASSERT_TRUE(r.common->min_play.has_value());
  EXPECT_GE(*r.common->min_play, 0.25);
  EXPECT_LE(*r.common->min_play, 0.25 * 1.05);
  EXPECT_TRUE(r.common->converged);
}

// The common scale of pins-1 (play 3, minimal play 0.5): every play times s = 0.5 / 3.
TEST(MinPlaySearch, CommonScaleOfPins1) {
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "pins-1" / "scene.yaml");
  MinPlaySettings settings = Settings(4000);
  settings.per_part = false;
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, false), Bullet(), settings);
  ASSERT_TRUE(r.common.has_value());
  ASSERT_TRUE(r.common->min_play.has_value());
  EXPECT_LE(*r.common->min_play, 1.05 * 0.5 / 3);
  EXPECT_GE(*r.common->min_play, 0.98 * 0.5 / 3);
  EXPECT_TRUE(r.common->converged);
  ASSERT_TRUE(r.common->largest_failed.has_value());
  EXPECT_LT(*r.common->largest_failed, *r.common->min_play);
  // Every level has its evidence.
  for (const LevelRecord& l : r.common->levels) {
    EXPECT_GE(l.trials, 1);
    EXPECT_EQ(l.trial_records.size(), static_cast<std::size_t>(l.trials));
    if (l.successes == 0) {
      EXPECT_EQ(l.trials, settings.level.trials);
    }
  }
  EXPECT_TRUE(r.parts.empty());
  EXPECT_FALSE(r.interrupted);
  ExpectBracketWithinPrecision(*r.common, settings);
}

// A set interrupt flag stops at once and says so.
TEST(MinPlaySearch, InterruptStopsWithWhatWasFound) {
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "pins-1" / "scene.yaml");
  std::atomic<bool> stop{true};
  MinPlaySettings settings = Settings(4000);
  settings.level.stop = StopSignal(&stop, std::nullopt);
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, false), Bullet(), settings);
  EXPECT_TRUE(r.interrupted);
  ASSERT_TRUE(r.common.has_value());
  EXPECT_FALSE(r.common->min_play.has_value());
}

TEST(PlayLevel, ZeroPlayMakesThePartPassive) {
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "pins-2" / "scene.yaml");
  const Scene fixed = SceneWithPlays(scene, {0.0, 1.5});
  ASSERT_EQ(fixed.ActivePartIndices().size(), 1u);
  EXPECT_EQ(fixed.parts[fixed.ActivePartIndices()[0]].name, "pin-2");
  EXPECT_EQ(ActivePlays(fixed), std::vector<double>{1.5});
}

/// A bundled pins scene (play 3 per part) with a path found at those plays (seed 7, up to
/// 20000 iterations) and what the local optimiser needs to work on it.
struct PathAtPlayThree {
  explicit PathAtPlayThree(const std::string& model)
      : scene(LoadSceneFile(planner_testing::ModelsDir() / model / "scene.yaml")),
        options(Options(scene, false)),
        checker(collision::MakeBulletChecker(scene)),
        space(ConfigSpace::FromScene(scene, options)),
        analyser(collision::MakePenetrationAnalyser(scene, *checker)) {
    LevelSettings level;
    level.trials = 1;
    level.trial_time_s = 600.0;
    level.trial_iterations = 20000;
    found = RunPlayLevel(scene, std::vector<double>(space.PartCount(), 3.0), options, Bullet(), level, 7);
  }
  LocalOptimiserResult Optimise(const std::vector<double>& weights) const {
    return OptimisePlayLocally(*checker, space, found.path, *options.resolution, weights, analyser.get());
  }
  /// Verified at 10x by the product's checker, and judged free by FCL at 10x.
  bool VerifiedFinely(const std::vector<Configuration>& path) const {
    judge::ExpectJudgedFree(path, scene, space.InterpolationMode(), *options.resolution, checker->ContactTolerance());
    return VerifyPath(*checker, space, path, *options.resolution / 10).valid;
  }

  Scene scene;
  PlannerOptions options;
  std::unique_ptr<CollisionChecker> checker;
  ConfigSpace space;
  std::unique_ptr<PenetrationDepthAnalyser> analyser;
  LevelOutcome found;
};

// The local optimisation alone, from a path found at the scene's play 3: it gets pin-1's
// displacement down to within 5 % of its minimal play 0.5 and keeps the path verified.
TEST(LocalOptimiser, LowersPins1ToItsMinimalPlay) {
  const PathAtPlayThree p("pins-1");
  ASSERT_TRUE(p.found.Solved());
  const LocalOptimiserResult r = p.Optimise({1.0});
  EXPECT_TRUE(r.verified);
  EXPECT_LE(r.objective_after, r.objective_before);
  EXPECT_LE(r.objective_after, 0.5 * 1.05);
  EXPECT_GE(r.objective_after, 0.5 * 0.98);
  EXPECT_TRUE(p.VerifiedFinely(r.path));
  EXPECT_NEAR(PlayObjective(r.path, {1.0}), r.objective_after, 1e-12);
}

// pins-4 (README: pin-1 needs 0.5, pin-4 1.25, play 3 each): from a path found at the
// scene's plays the local optimisation gets pin-1 alone, and the common scale, to within
// 5 % of their minimal plays. pin-1 binds while pin-2..4 keep their offsets; the pushes
// must carry the block against the wall opposite the pin (where it once stalled at 0.62).
TEST(LocalOptimiser, LowersPins4Pin1AndTheCommonScaleToTheirMinimalPlays) {
  const PathAtPlayThree p("pins-4");
  ASSERT_TRUE(p.found.Solved());
  const LocalOptimiserResult pin1 = p.Optimise({1.0, 0.0, 0.0, 0.0});
  EXPECT_TRUE(pin1.verified);
  EXPECT_LE(pin1.objective_after, 0.5 * 1.05);
  EXPECT_GE(pin1.objective_after, 0.5 * 0.98);
  EXPECT_TRUE(p.VerifiedFinely(pin1.path));
  const std::vector<double> common(4, 1.0 / 3.0);
  const LocalOptimiserResult scale = p.Optimise(common);
  EXPECT_LE(scale.objective_after, 1.25 / 3.0 * 1.05);
  EXPECT_GE(scale.objective_after, 1.25 / 3.0 * 0.98);
  EXPECT_TRUE(p.VerifiedFinely(scale.path));
  EXPECT_NEAR(PlayObjective(scale.path, common), scale.objective_after, 1e-12);
}

// Every part a suspect (`--suspects all:PLAY`): of the lid and four far boxes, all active
// with play 1.5 (the cup excepted), min-play names the lid alone as needed (it blocks half the
// cup's opening: tests/core/removal_test_scenes.h), with a removal goal.
TEST(MinPlaySearch, WithEveryPartASuspectOnlyTheNeededPartIsNamed) {
  Scene scene = removal_testing::CupScene(Eigen::Vector3d::UnitZ(), 0.0, 4, 0.0);
  scene.suspects_except = {"cup"};
  ApplySuspectsAll(scene, 1.5);
  ASSERT_EQ(scene.ActivePartIndices().size(), 5u);
  MinPlaySettings settings = Settings(1000);
  settings.common = false;
  settings.precision = 0.1;
  const MinPlayResult r = SearchMinimalPlay(scene, Options(scene, false), Bullet(), settings);
  ASSERT_EQ(r.parts.size(), 5u);
  for (const PlaySearch& s : r.parts) {
    SCOPED_TRACE(s.name);
    ASSERT_TRUE(s.necessity.has_value());
    EXPECT_EQ(s.necessity->needed, s.name == "lid");
  }
  ASSERT_TRUE(r.parts[0].min_play.has_value());
  EXPECT_GE(*r.parts[0].min_play, 0.5 * 0.98);
  EXPECT_LE(*r.parts[0].min_play, 0.5 * 1.15);
}

}  // namespace
}  // namespace nudge

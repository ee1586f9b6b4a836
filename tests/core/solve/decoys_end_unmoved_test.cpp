// Parts that need not move end with zero displacement (issue 20): `nudge plan`'s sequence
// (core/solve/solve_and_analyse.h, with the post-processing's minimisation and zeroing,
// core/path/path_postprocess.h) on scenes with decoys, at fixed seeds. On the bend channel
// (tests/core/channel_scene.h) the search tilts the robot in the narrow legs; before the
// upright second attempt of the zeroing, seeds 4 and 8 left decoy-c moved (0.24 and 0.13 mm)
// and seed 9 left it 0.012 mm off (below the resolution, so never tried).
// The bundled channel-bends and decoys-16 are also planned with the whole world turned off
// the axes: the zeroing's axis pushes were along the world's axes only, and there (session
// 18, seeds 1-20) channel-bends left a decoy moved in 14 runs and decoys-16 in 19; with the
// robot's own axes among the pushes, 0 and 7; with the pushes across the travel only, 0 and 2.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/plan/planner.h"
#include "core/geometry/pose.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_motion.h"
#include "core/solve/solve_and_analyse.h"
#include "tests/core/channel_scene.h"
#include "tests/core/planner_test_scenes.h"
#include "tests/support/judged_path.h"

namespace nudge {
namespace {

struct Truth {
  std::string part;
  bool needed;
  double minimal_play;
};

/// Plans `scene` at `seed` as `nudge plan` does and checks every part against `truth`:
/// a part not needed has every offset exactly 0, a needed one moved at least its minimal
/// play (less would be a path through it).
void ExpectDecoysUnmoved(const Scene& scene, std::uint64_t seed, const std::vector<Truth>& truth) {
  SCOPED_TRACE(scene.name + " seed " + std::to_string(seed));
  PlannerOptions options = scene.planner;
  options.seed = seed;
  options.resolution = DefaultResolution(scene);
  options.range = DefaultRange(scene);
  const auto checker = collision::MakeBulletChecker(scene);
  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  SolveSettings settings;
  settings.depth_pass = DepthPass::kReportedPath;
  settings.analyser = [&analyser]() { return analyser.get(); };
  // The iteration budget stops the search; the time limit is never reached.
  const StopCondition stop(600.0, std::uint64_t{200000});
  const PlanReport report = MakePlanReport(scene, options, "bullet", SolveAndAnalyse(scene, options, *checker, stop, settings));
  ASSERT_EQ(report.status, PlanStatus::kSolved);
  judge::ExpectJudgedFree(report.path, scene, options.interpolation, *options.resolution,
                          checker->ContactTolerance());
  ASSERT_EQ(report.parts.size(), truth.size());
  for (std::size_t q = 0; q < truth.size(); ++q) {
    const PartDisplacement& d = report.parts[q];
    ASSERT_EQ(d.name, truth[q].part);
    if (truth[q].needed) {
      EXPECT_TRUE(d.moved) << d.name;
      EXPECT_GE(d.max_displacement, 0.98 * truth[q].minimal_play) << d.name;
    } else {
      EXPECT_EQ(d.max_displacement, 0.0) << d.name << " need not move";
      EXPECT_FALSE(d.moved) << d.name;
    }
  }
}

std::vector<Truth> ReadmeTruth(const std::string& name) {
  std::vector<Truth> truth;
  for (const auto& e : planner_testing::ReadExpectedOutcome(planner_testing::ModelsDir() / name / "README.md"))
    truth.push_back({e.name, e.must_move, e.minimal_play});
  return truth;
}

TEST(DecoysEndUnmoved, BendChannel) {
  const Scene scene = testing::BendChannelScene();
  std::vector<Truth> truth;
  for (const testing::ChannelTruth& t : testing::kBendChannelTruth) truth.push_back({t.part, t.needed, t.minimal_play});
  for (const std::uint64_t seed : {1, 4, 8, 9, 10}) ExpectDecoysUnmoved(scene, seed, truth);
}

TEST(DecoysEndUnmoved, Fig1Screws) {
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "fig1-screws" / "scene.yaml");
  for (const std::uint64_t seed : {1, 2, 3}) ExpectDecoysUnmoved(scene, seed, ReadmeTruth("fig1-screws"));
}

// decoys-16 seed 16: stud-15 (needed, on leg D's -x wall) and stud-16 (a decoy on its +y
// wall, at the same height) both touch the robot where the zeroing of stud-16 inserts a
// configuration; no one candidate direction cleared both, so stud-16 was left at 0.305 mm.
// The sum of the two parts' ways out clears them at once (core/path/push_candidates.h, 3b).
TEST(DecoysEndUnmoved, Decoys16BetweenTwoStuds) {
  const Scene scene = LoadSceneFile(planner_testing::ModelsDir() / "decoys-16" / "scene.yaml");
  ExpectDecoysUnmoved(scene, 16, ReadmeTruth("decoys-16"));
}

// Both scenes closed round the block: every path leaves by the channel (their READMEs), so
// the larger bounds of the moved scene (core/scene/scene_motion.h) keep their answers.
TEST(DecoysEndUnmoved, ChannelsTurnedOffTheWorldAxes) {
  Pose X;
  X.rotation = RotationFromRpyDeg(23, -37, 51);
  X.position = Eigen::Vector3d(7, -3, 11);
  const auto scene = [&X](const std::string& name) {
    return MovedScene(LoadSceneFile(planner_testing::ModelsDir() / name / "scene.yaml"), X);
  };
  // With the world's axes alone: pin-3 or pin-4, and studs 04, 07, 08, 12 or 13, left moved.
  ExpectDecoysUnmoved(scene("channel-bends"), 1, ReadmeTruth("channel-bends"));
  ExpectDecoysUnmoved(scene("decoys-16"), 1, ReadmeTruth("decoys-16"));
  // decoys-16 seed 5 left stud-13 at 0.24 mm while a push could move the robot back along its
  // way: on seed 4 a push that cleared a stud's end mostly so became the attempt's preferred
  // direction, and the pushes after it crept along leg C, inserting configurations, until the
  // attempt gave up. Pushes now go across the travel only.
  ExpectDecoysUnmoved(scene("decoys-16"), 5, ReadmeTruth("decoys-16"));
  // Seed 4 left stud-13 at 0.69 mm: a contact recurring just before the pose an insertion had
  // placed copied that pose's shift and grew it by the margin each time, until the attempt
  // ran out of pushes (core/path/displacement_zeroing.cpp, InsertAndPush).
  ExpectDecoysUnmoved(scene("decoys-16"), 4, ReadmeTruth("decoys-16"));
}

}  // namespace
}  // namespace nudge

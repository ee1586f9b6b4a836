// The narrow-passage shots (core/plan/narrow_passage_sampler.h) on a scene of balls whose
// answers are exact (tests/core/sphere_checker.h): the robot is the unit ball, two balls of
// radius 5 centred at x = +-6.05 leave a gap |x| <= 0.05 + r^2 / 12 (r the distance from the
// x axis, from (6.05 - x)^2 + r^2 >= 6^2) in the box |x|, |y|, |z| <= 0.5 of the robot's
// position: about 12 % of the box is free, the rest inside one ball or the other.

#include "core/plan/narrow_passage_sampler.h"

#include <gtest/gtest.h>

#include "tests/core/sphere_checker.h"

namespace nudge {
namespace {

using testing::SphereChecker;
using testing::SphereScene;

Scene GapScene(double play) {
  Scene s = SphereScene(1.0, {{{-6.05, 0, 0}, 5.0}, {{6.05, 0, 0}, 5.0}}, {play, play});
  s.bounds.min = Eigen::Vector3d(-0.5, -0.5, -0.5);
  s.bounds.max = Eigen::Vector3d(0.5, 0.5, 0.5);
  return s;
}

bool InGap(const Configuration& q) {
  return (q.robot.position - Eigen::Vector3d(-6.05, 0, 0)).norm() > 6.0 &&
         (q.robot.position - Eigen::Vector3d(6.05, 0, 0)).norm() > 6.0;
}

struct Draws {
  int in_gap = 0;
  std::uint64_t checks = 0;
  std::vector<Configuration> shots;
};

Draws Shots(const Scene& scene, NarrowSampler kind, int n) {
  PlannerOptions options;
  options.narrow_sampler = kind;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  SphereChecker checker(scene, CheckerOptions{}, false);
  StateSampler base(space, options);
  const NarrowPassageSampler sampler(space, kind);
  const std::vector<Configuration> tree{space.AtRest(Pose{})};
  Rng rng(7);
  Draws d;
  for (int i = 0; i < n; ++i) {
    d.shots.push_back(sampler.Sample(rng, base, tree, checker, d.checks));
    EXPECT_TRUE(space.Satisfies(d.shots.back()));
    if (InGap(d.shots.back())) ++d.in_gap;
  }
  return d;
}

TEST(NarrowPassageSampler, OffIsTheNormalShotAndChecksNothing) {
  const Scene scene = GapScene(0.0);
  const Draws off = Shots(scene, NarrowSampler::kOff, 200);
  EXPECT_EQ(off.checks, 0u);
  PlannerOptions options;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  StateSampler base(space, options);
  const std::vector<Configuration> tree{space.AtRest(Pose{})};
  Rng rng(7);
  for (const Configuration& q : off.shots) {
    const Configuration expected = base.SampleSpace(rng, tree);
    EXPECT_EQ(q.robot.position, expected.robot.position);
    EXPECT_EQ(q.robot.rotation.coeffs(), expected.robot.rotation.coeffs());
  }
}

TEST(NarrowPassageSampler, BridgeAndGaussianShotsLandInTheGap) {
  const Scene scene = GapScene(0.0);
  const int n = 2000;
  const Draws off = Shots(scene, NarrowSampler::kOff, n);
  const Draws bridge = Shots(scene, NarrowSampler::kBridge, n);
  const Draws gaussian = Shots(scene, NarrowSampler::kGaussian, n);
  // Uniform: about 12 % free. Half the shots test; nearly every test in this box passes
  // within its tries, and every passing one is free, so about 0.5 * 12 % + 0.5 = 56 %.
  EXPECT_LT(off.in_gap, n / 5);
  EXPECT_GT(bridge.in_gap, 2 * off.in_gap);
  EXPECT_GT(gaussian.in_gap, 2 * off.in_gap);
  EXPECT_GT(bridge.checks, static_cast<std::uint64_t>(n / 2));
  EXPECT_GT(gaussian.checks, static_cast<std::uint64_t>(n / 2));
}

TEST(NarrowPassageSampler, ActivePartsDoNotMakeAPassage) {
  // The same balls, active: at rest they block nothing the test counts (they may move), so
  // no test passes and every shot is a normal one: the gap gets its uniform share only.
  const int n = 2000;
  const Draws off = Shots(GapScene(0.5), NarrowSampler::kOff, n);
  const Draws bridge = Shots(GapScene(0.5), NarrowSampler::kBridge, n);
  EXPECT_LT(bridge.in_gap, n / 5);
  EXPECT_LT(std::abs(bridge.in_gap - off.in_gap), n / 20);
}

}  // namespace
}  // namespace nudge

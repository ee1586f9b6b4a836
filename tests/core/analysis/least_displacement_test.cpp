// The quick least displacement of `nudge plan` (core/analysis/least_displacement.h) on the
// tab scene, whose answer is known by hand (tests/core/box_scenes.h: the tab must move
// 0.5 along +x, the bystander not at all), with both collision backends.

#include "core/analysis/least_displacement.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/path/path_verifier.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace least_displacement_test {

using Backend = collision::Backend;
using V = Eigen::Vector3d;
using testing::At;

class LeastDisplacementTest : public ::testing::TestWithParam<Backend> {};

TEST_P(LeastDisplacementTest, CapsTheTabAtWhatItMustMoveAndTheBystanderAtZero) {
  const Scene scene = testing::TabScene();
  const auto checker = collision::MakeChecker(scene, GetParam());
  PlannerOptions options;
  options.interpolation = ObstacleInterpolation::kTeleport;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  constexpr double kResolution = 0.05;
  // The tab pushed 2 (four times what it needs), the bystander moved for nothing.
  const Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 10, {V(2, 0, 0), V(0, 1, 0)}),
                     At(0, 0, 10, {V::Zero(), V::Zero()})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution / 10).valid);

  const LeastDisplacement least = FindLeastDisplacements(*checker, space, path, kResolution, kResolution / 10, {});
  ASSERT_EQ(least.caps.size(), 2u);
  ASSERT_TRUE(least.caps[0] && least.caps[1]);
  EXPECT_FALSE(least.cut_short);
  EXPECT_GE(*least.caps[0], 0.5) << "the tab intrudes 0.5 into the robot's sweep";
  EXPECT_LE(*least.caps[0], 0.5 + kResolution + checker->ContactTolerance() + 1e-9);
  EXPECT_EQ(*least.caps[1], 0.0) << "the bystander is never in the way";
  // The cap is a path that passes: an upper bound, re-verified.
  EXPECT_TRUE(VerifyPath(*checker, space, CapOffsets(path, 0, *least.caps[0]), kResolution / 10).valid);
  EXPECT_FALSE(VerifyPath(*checker, space, CapOffsets(path, 0, 0.45), kResolution).valid);
  EXPECT_GT(least.verifications, 3u);
}

TEST(LeastDisplacement, CapShortensOnlyLongerOffsetsAlongTheirDirection) {
  const Path path = {At(0, 0, 0, {V(3, 4, 0), V(1, 0, 0)}), At(0, 0, 1, {V(0.3, 0, 0), V(0, 2, 0)})};
  const Path capped = CapOffsets(path, 0, 1.0);
  EXPECT_TRUE(capped[0].offsets[0].isApprox(V(0.6, 0.8, 0)));
  EXPECT_EQ(capped[1].offsets[0], V(0.3, 0, 0));
  EXPECT_EQ(capped[1].offsets[1], V(0, 2, 0)) << "other parts keep theirs";
}

TEST(LeastDisplacement, AStopBeforeTheStartLeavesEveryCapUnknown) {
  const Scene scene = testing::TabScene();
  const auto checker = collision::MakeChecker(scene, Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 10, {V(2, 0, 0), V::Zero()})};
  const LeastDisplacement least =
      FindLeastDisplacements(*checker, space, path, 0.05, 0.005, StopSignal::After(1e-9));
  ASSERT_EQ(least.caps.size(), 2u);
  EXPECT_FALSE(least.caps[0].has_value());
  EXPECT_TRUE(least.cut_short);
}

INSTANTIATE_TEST_SUITE_P(Backends, LeastDisplacementTest, ::testing::Values(Backend::kBullet, Backend::kFcl),
                         [](const auto& info) { return std::string(collision::ToString(info.param)); });

}  // namespace least_displacement_test
}  // namespace nudge

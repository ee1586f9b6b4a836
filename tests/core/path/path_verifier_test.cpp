// VerifyPath: a path that discrete checking at resolution r lets through but that collides
// at r / 10 (a thin wall between two checked poses), and the other defects.

#include "core/path/path_verifier.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::At;
using testing::BoxPart;
using testing::BoxScene;
using V = Eigen::Vector3d;

/// A robot cube of half-size 0.1 travels along x from 0 to 10; a passive wall x in
/// [4.4, 4.6] stands across its way. At r = 1 the checked poses are x = 1, 2, ..., 10 and
/// the robot spans [3.9, 4.1] and [4.9, 5.1] next to the wall: free. At r = 0.1 the pose
/// x = 4.3 already touches the wall's face (t = 0.43).
Scene ThinWallScene() {
  return BoxScene({0.1, 0.1, 0.1}, {BoxPart("wall", {4.4, -1, -1}, {4.6, 1, 1})}, {-1, -5, -5},
                  {11, 5, 5});
}

TEST(PathVerifier, ThinWallPassesAtRButFailsAtTenthOfR) {
  const Scene scene = ThinWallScene();
  for (const auto backend : {collision::Backend::kBullet, collision::Backend::kFcl}) {
    const auto checker = collision::MakeChecker(scene, backend);
    const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
    const Path path = {At(0, 0, 0, {}), At(10, 0, 0, {})};
    const PathVerification coarse = VerifyPath(*checker, space, path, 1.0);
    EXPECT_TRUE(coarse.valid) << collision::ToString(backend);
    EXPECT_EQ(coarse.motion_checks, 1u);
    const PathVerification fine = VerifyPath(*checker, space, path, 0.1);
    ASSERT_FALSE(fine.valid) << collision::ToString(backend);
    ASSERT_EQ(fine.defects.size(), 1u);
    const PathDefect& d = fine.defects[0];
    EXPECT_EQ(d.kind, PathDefect::Kind::kSegmentInCollision);
    EXPECT_EQ(d.index, 0u);
    EXPECT_NEAR(d.fraction, 0.43, 0.011);
    EXPECT_EQ(d.contacts.passive, std::vector<std::size_t>{0});
    EXPECT_TRUE(d.contacts.active.empty());
  }
}

TEST(PathVerifier, ReportsTheStartAndEverySegmentThatFails) {
  const Scene scene = ThinWallScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  // Starts inside the wall, crosses it again on the way back.
  const Path path = {At(4.5, 0, 0, {}), At(10, 0, 0, {}), At(8, 0, 0, {}), At(0, 0, 0, {})};
  const PathVerification v = VerifyPath(*checker, space, path, 0.1);
  ASSERT_FALSE(v.valid);
  ASSERT_EQ(v.defects.size(), 3u);
  EXPECT_EQ(v.defects[0].kind, PathDefect::Kind::kStartInCollision);
  EXPECT_EQ(v.defects[1].kind, PathDefect::Kind::kSegmentInCollision);
  EXPECT_EQ(v.defects[1].index, 0u);  // leaves the wall: the first pose t = 0.1 / 5.5 still touches
  EXPECT_EQ(v.defects[2].index, 2u);
  EXPECT_EQ(v.motion_checks, 3u);
}

TEST(PathVerifier, AConfigurationOutsideTheSpaceIsADefectAndNotQueried) {
  Scene scene = BoxScene({0.1, 0.1, 0.1}, {BoxPart("tab", {4, 4, 4}, {5, 5, 5}, 1.0)}, {-1, -1, -1},
                         {11, 1, 1});
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const Path path = {At(0, 0, 0, {V::Zero()}), At(10, 0, 0, {V(1.5, 0, 0)}),  // beyond the play
                     At(12, 0, 0, {V::Zero()})};                                // beyond the bounds
  const PathVerification v = VerifyPath(*checker, space, path, 0.1);
  ASSERT_FALSE(v.valid);
  ASSERT_EQ(v.defects.size(), 2u);
  EXPECT_EQ(v.defects[0].kind, PathDefect::Kind::kOutsideSpace);
  EXPECT_EQ(v.defects[0].index, 1u);
  EXPECT_EQ(v.defects[1].index, 2u);
  EXPECT_EQ(v.motion_checks, 0u);
  EXPECT_FALSE(VerifyPath(*checker, space, Path{}, 0.1).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, Path{At(0, 0, 0, {V::Zero()})}, 0.1).valid);
}

}  // namespace
}  // namespace nudge

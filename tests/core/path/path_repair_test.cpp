// RepairPath: the re-verification at r / 10 catches what r missed, and the repair either
// fixes it (a detour around a thin wall, a re-grown offset) or gives up and says so.

#include "core/path/path_repair.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/path/displacement_minimiser.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::At;
using testing::BoxPart;
using testing::BoxScene;
using V = Eigen::Vector3d;

/// tests/core/path/path_verifier_test.cpp's thin wall; `room` is the half-width of the bounds
/// across the travel (0: the robot can only move along the x axis).
Scene ThinWallScene(double room) {
  return BoxScene({0.1, 0.1, 0.1}, {BoxPart("wall", {4.4, -1, -1}, {4.6, 1, 1})},
                  {-1, -room, -room}, {11, room, room});
}

TEST(PathRepair, DetoursAroundAThinWallThatTheCoarseCheckMissed) {
  const Scene scene = ThinWallScene(5);
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path path = {At(0, 0, 0, {}), At(10, 0, 0, {})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, 1.0).valid);
  Path ceiling = path;
  const RepairStats stats = RepairPath(*checker, space, path, ceiling, 0.1);
  EXPECT_TRUE(stats.repaired);
  EXPECT_TRUE(stats.final_verification.valid);
  EXPECT_TRUE(VerifyPath(*checker, space, path, 0.1).valid);
  EXPECT_GE(stats.waypoints_inserted, 1u);
  EXPECT_EQ(stats.segments_failed, 1u);
  EXPECT_EQ(stats.segments_repaired, 1u);
  EXPECT_EQ(path.size(), 2 + stats.waypoints_inserted);
  EXPECT_EQ(ceiling.size(), path.size()) << "kept parallel";
  EXPECT_EQ(path.front().robot.position, V(0, 0, 0));
  EXPECT_EQ(path.back().robot.position, V(10, 0, 0));
  // The detour leaves the x axis by more than the wall's half-width minus the robot's.
  double widest = 0.0;
  for (const auto& c : path) widest = std::max(widest, c.robot.position.tail<2>().norm());
  EXPECT_GT(widest, 1.0);
}

TEST(PathRepair, RefusesWhenNoDetourFitsTheBounds) {
  const Scene scene = ThinWallScene(0);
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path path = {At(0, 0, 0, {}), At(10, 0, 0, {})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, 1.0).valid);
  Path ceiling = path;
  const RepairStats stats = RepairPath(*checker, space, path, ceiling, 0.1);
  EXPECT_FALSE(stats.repaired);
  ASSERT_FALSE(stats.final_verification.valid);
  ASSERT_FALSE(stats.final_verification.defects.empty());
  EXPECT_EQ(stats.final_verification.defects[0].contacts.passive, std::vector<std::size_t>{0});
  EXPECT_EQ(stats.segments_repaired, 0u);
  EXPECT_EQ(stats.rounds, RepairOptions{}.max_rounds);
}

/// A plate robot (half-size 0.1 along its travel x, 1 across) passes a thin active bump
/// x in [0.4, 0.6] that reaches 0.15 into its y range (y from 0.85). At r = 1 the checked
/// poses x = -4, ..., 5 never meet the bump, so minimisation at r drops its offset to 0;
/// at r = 0.1 the poses near x = 0.5 meet it, and the offset must grow back: 0.1 along +y
/// still overlaps the robot, 0.2 clears it.
Scene BumpScene() {
  return BoxScene({0.1, 1, 1}, {BoxPart("bump", {0.4, 0.85, -0.5}, {0.6, 2, 0.5}, 1.0)},
                  {-6, -1, -1}, {6, 1, 1});
}

TEST(PathRepair, RegrowsAnOffsetThatMinimisationAtTheCoarseResolutionDropped) {
  const Scene scene = BumpScene();
  for (const auto backend : {collision::Backend::kBullet, collision::Backend::kFcl}) {
    const auto checker = collision::MakeChecker(scene, backend);
    const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
    Path path = {At(-5, 0, 0, {V::Zero()}), At(5, 0, 0, {V(0, 0.5, 0)})};
    ASSERT_TRUE(VerifyPath(*checker, space, path, 0.1).valid);
    Path ceiling = path;
    MinimiseDisplacements(*checker, space, path, 1.0);
    EXPECT_EQ(path[1].offsets[0], V::Zero()) << "valid at r = 1 without the bump moving";
    ASSERT_TRUE(VerifyPath(*checker, space, path, 1.0).valid);
    ASSERT_FALSE(VerifyPath(*checker, space, path, 0.1).valid);

    const RepairStats stats = RepairPath(*checker, space, path, ceiling, 0.1);
    EXPECT_TRUE(stats.repaired) << collision::ToString(backend);
    EXPECT_EQ(stats.offsets_regrown, 1u);
    EXPECT_EQ(stats.waypoints_inserted, 0u);
    ASSERT_EQ(path.size(), 2u);
    EXPECT_NEAR(path[1].offsets[0].y(), 0.2, 1e-12) << collision::ToString(backend);
    EXPECT_EQ(path[1].offsets[0].x(), 0.0);
    EXPECT_TRUE(VerifyPath(*checker, space, path, 0.1).valid);
  }
}

TEST(PathRepair, DelaysAJumpThatTheFirstCheckedPoseSteppedOver) {
  // The robot cube of tests/core/box_scenes.h's tab scene starts at z = 1.3, its bottom
  // (z = 0.3) below the tab's top (0.5), the tab pushed clear (1, 0, 0); it rises to
  // z = 10 where the tab is back at 0. With teleportation the tab is at 0 for every
  // t > 0: at t -> 0+ (the jump pose) the robot still overlaps it. The verification
  // checks the jump pose at every resolution (before it did, the path passed at r = 0.5,
  // whose first pose z = 1.78 has left, and failed only at r = 0.05, whose pose z = 1.35
  // has not). No offset of the goal can grow (it is 0, as before minimisation); letting
  // the tab jump once the robot is above z = 1.5 repairs it.
  const Scene scene = testing::TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path path = {At(0, 0, 1.3, {V(1, 0, 0), V::Zero()}), At(0, 0, 10, {V::Zero(), V::Zero()})};
  const PathVerification coarse = VerifyPath(*checker, space, path, 0.5);
  ASSERT_FALSE(coarse.valid);
  EXPECT_EQ(coarse.defects.at(0).fraction, 0.0) << "at the jump pose";
  EXPECT_EQ(coarse.defects.at(0).contacts.active, (std::vector<std::size_t>{0}));
  const PathVerification fine = VerifyPath(*checker, space, path, 0.05);
  ASSERT_FALSE(fine.valid);
  EXPECT_EQ(fine.defects.at(0).fraction, 0.0);
  Path ceiling = path;
  const RepairStats stats = RepairPath(*checker, space, path, ceiling, 0.05);
  EXPECT_TRUE(stats.repaired);
  EXPECT_EQ(stats.jumps_delayed, 1u);
  EXPECT_EQ(stats.waypoints_inserted, 0u);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1].offsets[0], V(1, 0, 0)) << "the tab still where the start had it";
  EXPECT_GE(path[1].robot.position.z(), 1.5 - 0.05) << "the robot has (nearly) left the tab";
  EXPECT_LT(path[1].robot.position.z(), 10.0);
  EXPECT_EQ(path[1].robot.position.head<2>(), Eigen::Vector2d::Zero()) << "on the segment";
  EXPECT_TRUE(VerifyPath(*checker, space, path, 0.05).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, path, 0.5).valid);
}

}  // namespace
}  // namespace nudge

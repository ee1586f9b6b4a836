// TrimAtGoalRegion (core/path/region_trim.h) on hand-made paths out of the cup
// (tests/core/removal_test_scenes.h), and the whole post-processing of a planned removal.

#include "core/path/region_trim.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/path/path_postprocess.h"
#include "core/plan/planner.h"
#include "tests/core/removal_test_scenes.h"

namespace nudge {
namespace {

using removal_testing::CupScene;

Configuration Config(double x, double y, double z, double lid_x) {
  Configuration q;
  q.robot.position = {x, y, z};
  q.offsets = {Eigen::Vector3d(lid_x, 0, 0)};
  return q;
}

// Up out of the cup with the lid moved 1 along +x: the robot is in the region (its bottom
// above the lid's top z = 2 by the margin sqrt(3) / 5, so z >= 3.35) from z = 4 on.
TEST(RegionTrim, ThePathEndsAtItsFirstConfigurationInTheRegionWithTheLastOffsets) {
  const Scene scene = CupScene(Eigen::Vector3d::UnitZ());
  const auto checker = collision::MakeBulletChecker(scene);
  const ConfigSpace space = ConfigSpace::FromScene(scene, {});
  const RemovalRegion region = RemovalRegion::FromScene(scene);
  Path path = {Config(0, 0, 0, 0), Config(0, 0, 0, 1), Config(-0.4, 0, 4, 1), Config(-0.4, 0, 6, 1),
               Config(-0.4, 0, 6, 0)};
  ASSERT_TRUE(VerifyPath(*checker, space, path, 0.01).valid);
  const RegionTrimStats stats = TrimAtGoalRegion(*checker, space, region, path, 0.01);
  EXPECT_TRUE(stats.trimmed);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[2].robot.position, Eigen::Vector3d(-0.4, 0, 4));
  EXPECT_EQ(path[3].robot.position, Eigen::Vector3d(-0.4, 0, 4));
  EXPECT_EQ(path[3].offsets[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(stats.configurations_removed, 1u);
  EXPECT_TRUE(VerifyPath(*checker, space, path, 0.01).valid);

  // Nothing before the end in the region: unchanged.
  Path short_path = {Config(0, 0, 0, 0), Config(0, 0, 0, 1), Config(-0.4, 0, 4, 1)};
  EXPECT_FALSE(TrimAtGoalRegion(*checker, space, region, short_path, 0.01).trimmed);
  EXPECT_EQ(short_path.size(), 3u);
}

// The post-processing of a planned removal keeps the end in the region and the path verified.
TEST(RegionTrim, APlannedRemovalIsPostProcessedIntoAVerifiedPathEndingInTheRegion) {
  const Scene scene = CupScene(std::nullopt);
  const auto checker = collision::MakeBulletChecker(scene);
  PlannerOptions options;
  options.seed = 2;
  const PlanResult plan = Plan(scene, options, *checker, StopCondition(0.0, 20000));
  ASSERT_EQ(plan.status, PlanStatus::kSolved);
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  PostProcessOptions post_options;
  post_options.max_motion_checks = 2000;
  const PostProcessResult post =
      PostProcessPath(*checker, space, scene, plan.path, DefaultResolution(scene), plan.seed, post_options);
  ASSERT_TRUE(post.Verified()) << post.failure;
  EXPECT_TRUE(RemovalRegion::FromScene(scene).Contains(post.path.back().robot));
  EXPECT_EQ(post.path.front().robot.position, scene.robot.start.position);
}

}  // namespace
}  // namespace nudge

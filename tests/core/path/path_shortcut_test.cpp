// ShortcutPath: shorter, still valid (at r and, in free space, at r / 10), endpoints kept,
// reproducible from the seed, never through an obstacle.

#include "core/path/path_shortcut.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/path/path_length.h"
#include "core/path/path_verifier.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::At;
using testing::BoxPart;
using testing::BoxScene;
using testing::TabScene;
using V = Eigen::Vector3d;

constexpr double kResolution = 0.05;

/// A zigzag through the tab scene with the tab pushed far enough (2.5 along +x: the robot
/// strays at most 0.3 towards it) on every segment.
Path Zigzag() {
  const V tab(2.5, 0, 0);
  return {At(0, 0, -10, {V::Zero(), V::Zero()}), At(-0.3, 0.5, -6, {tab, V::Zero()}),
          At(0.3, -0.5, -2, {tab, V::Zero()}),   At(-0.3, 0.5, 2, {tab, V::Zero()}),
          At(0.3, -0.5, 6, {tab, V::Zero()}),    At(0, 0, 10, {tab, V::Zero()})};
}

TEST(PathShortcut, StraightensAZigzagAndKeepsItValid) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path path = Zigzag();
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  const double raw_length = RobotPathLength(space, path);
  Rng rng(7);
  const ShortcutStats stats = ShortcutPath(*checker, space, path, kResolution, rng);

  EXPECT_DOUBLE_EQ(stats.length_before, raw_length);
  EXPECT_DOUBLE_EQ(stats.length_after, RobotPathLength(space, path));
  EXPECT_LT(stats.length_after, raw_length);
  EXPECT_LT(stats.length_after, 20.0 * 1.01) << "the straight line is 20 long";
  EXPECT_GE(stats.length_after, 20.0 - 1e-9);
  EXPECT_GT(stats.accepted + stats.waypoints_removed, 0);
  EXPECT_EQ(stats.waypoints_before, 6u);
  EXPECT_EQ(stats.waypoints_after, path.size());
  EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution / 10).valid);
  EXPECT_EQ(path.front().robot.position, V(0, 0, -10));
  EXPECT_EQ(path.back().robot.position, V(0, 0, 10));
  EXPECT_EQ(path.back().offsets, Zigzag().back().offsets);
}

TEST(PathShortcut, SameSeedSamePath) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path a = Zigzag(), b = Zigzag(), c = Zigzag();
  Rng ra(11), rb(11), rc(12);
  ShortcutOptions options;
  options.remove_waypoints = false;  // compare the random part alone
  ShortcutPath(*checker, space, a, kResolution, ra, options);
  ShortcutPath(*checker, space, b, kResolution, rb, options);
  ShortcutPath(*checker, space, c, kResolution, rc, options);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].robot.position, b[i].robot.position);
    EXPECT_EQ(a[i].robot.rotation.coeffs(), b[i].robot.rotation.coeffs());
    EXPECT_EQ(a[i].offsets, b[i].offsets);
  }
  bool same = a.size() == c.size();
  for (std::size_t i = 0; same && i < a.size(); ++i) same = a[i].robot.position == c[i].robot.position;
  EXPECT_FALSE(same) << "another seed draws other shortcuts";
}

TEST(PathShortcut, NeverCutsThroughAnObstacle) {
  // The robot goes around a passive block standing between start and goal.
  const Scene scene = BoxScene({0.5, 0.5, 0.5}, {BoxPart("block", {-1, -3, -1}, {1, 3, 1})},
                               {-6, -6, -1}, {6, 6, 1});
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path path = {At(-5, 0, 0, {}), At(-5, 5, 0, {}), At(5, 5, 0, {}), At(5, 0, 0, {})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  Rng rng(3);
  const ShortcutStats stats = ShortcutPath(*checker, space, path, kResolution, rng);
  EXPECT_LT(stats.length_after, 20.0);
  // Around the block's corner (-1.5, 3.5) .. (1.5, 3.5) at least: |(-5,0)-(-1.5,3.5)| * 2 + 3.
  EXPECT_GT(stats.length_after, 2 * std::hypot(3.5, 3.5) + 3.0 - 1e-9);
  EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
}

TEST(PathShortcut, CarriesTheOffsetsWhenTheEndsOffsetsDoNotClear) {
  // The tab is pushed away (2, 0, 0) from B to C, and back at 0 from C (z = 2, clear of
  // the tab) to the goal. A straight shortcut from before the tab to a point after C
  // carries that point's offsets, 0, past the tab and hits it; carrying the offsets of the
  // shortcut's start and letting the tab jump back once the robot has passed does not.
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const V tab(2, 0, 0);
  Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, -8, {tab, V::Zero()}),
               At(1, 1, 2, {tab, V::Zero()}), At(0, 0, 10, {V::Zero(), V::Zero()})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  Rng rng(5);
  const ShortcutStats stats = ShortcutPath(*checker, space, path, kResolution, rng);
  EXPECT_GE(stats.carried, 1);
  EXPECT_LT(stats.length_after, stats.length_before);
  EXPECT_LT(stats.length_after, 20.0 * 1.01) << "nearly straight from start to goal";
  EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  EXPECT_EQ(path.back().offsets, (std::vector<V>{V::Zero(), V::Zero()}));
  // The tab jumps back to 0 only once the robot has passed it (with teleportation a
  // segment's parts are at its end's offsets from its start on).
  int jumps_back = 0;
  for (std::size_t k = 1; k < path.size(); ++k)
    if (path[k].offsets[0] == V::Zero() && path[k - 1].offsets[0] != V::Zero()) {
      ++jumps_back;
      EXPECT_GT(path[k - 1].robot.position.z(), 1.5) << k;
    }
  EXPECT_EQ(jumps_back, 1);
}

TEST(PathShortcut, LeavesShortPathsAlone) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 10, {V(2, 0, 0), V::Zero()})};
  const Path before = path;
  Rng rng(1);
  const ShortcutStats stats = ShortcutPath(*checker, space, path, kResolution, rng);
  EXPECT_EQ(stats.attempts, 0);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[1].offsets, before[1].offsets);
}

}  // namespace
}  // namespace nudge

#include <gtest/gtest.h>

#include "core/plan/play_clearance.h"
#include "tests/core/sphere_checker.h"

namespace nudge {
namespace {

using testing::SphereChecker;
using testing::SphereScene;

TEST(PlayClearance, EnoughPlayClearsTheRobot) {
  // Robot ball radius 1 at the origin, active ball radius 1 at x = 1.5: overlap 0.5.
  const Scene scene = SphereScene(1.0, {{{1.5, 0, 0}, 1.0}}, {0.6});
  SphereChecker checker(scene, {}, false);
  Configuration c;
  c.offsets = {Eigen::Vector3d::Zero()};
  ASSERT_TRUE(checker.TouchesPart(c, 0));
  const PlayClearance p = FindClearingOffset(checker, scene, c, 0);
  ASSERT_TRUE(p.cleared);
  EXPECT_LE(p.offset.norm(), 0.6 + 1e-12);
  Configuration cleared = c;
  cleared.offsets[0] = p.offset;
  EXPECT_FALSE(checker.TouchesPart(cleared, 0));
  EXPECT_EQ(p.offsets_tried, 1) << "the direction away from the robot comes first";
}

TEST(PlayClearance, TooLittlePlayDoesNot) {
  const Scene scene = SphereScene(1.0, {{{1.5, 0, 0}, 1.0}}, {0.4});
  SphereChecker checker(scene, {}, false);
  Configuration c;
  c.offsets = {Eigen::Vector3d::Zero()};
  const PlayClearance p = FindClearingOffset(checker, scene, c, 0, 64);
  EXPECT_FALSE(p.cleared);
  EXPECT_EQ(p.offsets_tried, 4 * (64 + 1));
}

TEST(PlayClearance, OtherActivePartsKeepTheirOffsets) {
  const Scene scene = SphereScene(1.0, {{{-1.5, 0, 0}, 1.0}, {{1.5, 0, 0}, 1.0}}, {0.6, 0.6});
  SphereChecker checker(scene, {}, false);
  Configuration c;
  c.offsets = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const PlayClearance p = FindClearingOffset(checker, scene, c, 1);
  ASSERT_TRUE(p.cleared);
  Configuration after = c;
  after.offsets[1] = p.offset;
  EXPECT_TRUE(checker.TouchesPart(after, 0));
  EXPECT_FALSE(checker.TouchesPart(after, 1));
}

}  // namespace
}  // namespace nudge

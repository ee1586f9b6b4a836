// Places along a path for `nudge render --at` (core/path/path_position.h).

#include "core/path/path_position.h"

#include <gtest/gtest.h>

#include "tests/core/box_scenes.h"

namespace nudge {
namespace path_position_test {

using V = Eigen::Vector3d;
using testing::At;

TEST(PathPosition, ParsesAnIndexAPercentageAndADistanceInTheScenesUnit) {
  std::string error;
  auto p = ParsePathPosition("3", Units::kMillimetre, error);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, PathPosition::Kind::kIndex);
  EXPECT_EQ(p->value, 3.0);
  p = ParsePathPosition("40%", Units::kMillimetre, error);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, PathPosition::Kind::kFraction);
  EXPECT_DOUBLE_EQ(p->value, 0.4);
  p = ParsePathPosition("12.5mm", Units::kMillimetre, error);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, PathPosition::Kind::kDistance);
  EXPECT_EQ(p->value, 12.5);
  EXPECT_TRUE(ParsePathPosition("2units", Units::kUnspecified, error));
  for (const char* bad : {"12.5cm", "-1", "150%", "2.5", "x", ""}) {
    error.clear();
    EXPECT_FALSE(ParsePathPosition(bad, Units::kMillimetre, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  ParsePathPosition("12.5cm", Units::kMillimetre, error);
  EXPECT_NE(error.find("(12.5mm)"), std::string::npos) << error;
}

TEST(PathPosition, InterpolatesBetweenStoredConfigurationsByRobotDistance) {
  const Scene scene = testing::TabScene();
  PlannerOptions options;
  options.interpolation = ObstacleInterpolation::kTeleport;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  const Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 0, {V(1, 0, 0), V::Zero()}),
                     At(0, 0, 10, {V(2, 0, 0), V::Zero()})};
  const Configuration mid = ConfigurationAtDistance(space, path, 15.0);
  EXPECT_TRUE(mid.robot.position.isApprox(V(0, 0, 5)));
  EXPECT_EQ(mid.offsets[0], V(2, 0, 0)) << "teleportation: the segment holds its end's offsets";
  EXPECT_EQ(ConfigurationAtDistance(space, path, 10.0).offsets[0], V(1, 0, 0)) << "a stored configuration";
  EXPECT_EQ(ConfigurationAtDistance(space, path, 99.0).robot.position, V(0, 0, 10)) << "clamped to the end";
  EXPECT_DOUBLE_EQ(DistanceAlong(space, path, {PathPosition::Kind::kFraction, 0.25}), 5.0);
  EXPECT_DOUBLE_EQ(DistanceAlong(space, path, {PathPosition::Kind::kIndex, 1}), 10.0);
  EXPECT_DOUBLE_EQ(DistanceAlong(space, path, {PathPosition::Kind::kDistance, 50}), 20.0);
}

}  // namespace path_position_test
}  // namespace nudge

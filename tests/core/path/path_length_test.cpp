// RobotPathLength: the sum of ConfigSpace::RobotDistance, by hand.

#include "core/path/path_length.h"

#include <numbers>

#include <gtest/gtest.h>

#include "core/geometry/pose.h"

namespace nudge {
namespace {

TEST(PathLength, SumsTranslationAndArcIgnoringOffsets) {
  ConfigSpaceParams params;
  params.bounds_min = Eigen::Vector3d(-10, -10, -10);
  params.bounds_max = Eigen::Vector3d(10, 10, 10);
  params.robot_radius = 2.0;
  params.plays = {1.0};
  const ConfigSpace space(params);
  Configuration a, b, c;
  a.offsets = b.offsets = c.offsets = {Eigen::Vector3d::Zero()};
  b.robot.position = Eigen::Vector3d(3, 4, 0);  // 5
  b.offsets[0] = Eigen::Vector3d(1, 0, 0);      // weighted 1e-3: does not count
  c.robot.position = b.robot.position;
  c.robot.rotation = RotationFromAxisAngle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);  // arc R pi / 2
  EXPECT_DOUBLE_EQ(RobotPathLength(space, {a, b, c}), 5.0 + 2.0 * std::numbers::pi / 2);
  EXPECT_EQ(RobotPathLength(space, {a}), 0.0);
  EXPECT_EQ(RobotPathLength(space, {}), 0.0);
}

}  // namespace
}  // namespace nudge

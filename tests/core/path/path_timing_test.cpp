// PathTimes: constant speed of the robot's farthest point, pauses for standing jumps, by hand.

#include "core/path/path_timing.h"

#include <numbers>

#include <gtest/gtest.h>

#include "core/geometry/pose.h"

namespace nudge {
namespace {

Configuration At(double x, double offset = 0.0) {
  Configuration c;
  c.robot.position = Eigen::Vector3d(x, 0, 0);
  c.offsets = {Eigen::Vector3d(offset, 0, 0)};
  return c;
}

TEST(PathTiming, TimeIsProportionalToTheSweep) {
  // 1, then a quarter turn whose arc is radius 2 * pi / 2 = pi, then 3.
  Configuration turned = At(1);
  turned.robot.rotation = RotationFromAxisAngle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);
  Configuration last = At(4);
  last.robot.rotation = turned.robot.rotation;
  const std::vector<double> t = PathTimes({At(0), At(1), turned, last}, 2.0, ObstacleInterpolation::kTeleport);
  const double total = 1.0 + std::numbers::pi + 3.0;
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_NEAR(t[1], kPathPlayTime * 1.0 / total, 1e-12);
  EXPECT_NEAR(t[2], kPathPlayTime * (1.0 + std::numbers::pi) / total, 1e-12);
  EXPECT_EQ(t[3], kPathPlayTime);
}

TEST(PathTiming, AStandingJumpIsAPauseAndLinearPartsCount) {
  // Teleportation: the part jumps while the robot stands: a pause, the rest at one speed.
  const Path path = {At(0), At(2), At(2, 1.0), At(4, 1.0)};
  const std::vector<double> t = PathTimes(path, 1.0, ObstacleInterpolation::kTeleport);
  const double moving = (kPathPlayTime - kStandingPause) / 2.0;
  EXPECT_NEAR(t[1], moving, 1e-12);
  EXPECT_NEAR(t[2], moving + kStandingPause, 1e-12);
  EXPECT_EQ(t[3], kPathPlayTime);
  // Linear interpolation: the part's motion relative to the robot is a sweep of its own.
  const std::vector<double> linear = PathTimes(path, 1.0, ObstacleInterpolation::kLinear);
  EXPECT_NEAR(linear[1], kPathPlayTime * 2.0 / 5.0, 1e-12);
  EXPECT_NEAR(linear[2], kPathPlayTime * 3.0 / 5.0, 1e-12);
}

TEST(PathTiming, DegeneratePaths) {
  EXPECT_TRUE(PathTimes({}, 1.0, ObstacleInterpolation::kTeleport).empty());
  EXPECT_EQ(PathTimes({At(0)}, 1.0, ObstacleInterpolation::kTeleport), std::vector<double>{0.0});
  // Nothing moves: equal segments.
  const std::vector<double> t = PathTimes({At(0), At(0), At(0)}, 1.0, ObstacleInterpolation::kTeleport);
  EXPECT_EQ(t, (std::vector<double>{0.0, kPathPlayTime / 2, kPathPlayTime}));
  // Many standing jumps take at most a quarter of the play time.
  Path jumps = {At(0)};
  for (int k = 1; k <= 40; ++k) jumps.push_back(At(0, 0.01 * k));
  jumps.push_back(At(1, 0.4));
  const std::vector<double> j = PathTimes(jumps, 1.0, ObstacleInterpolation::kTeleport);
  EXPECT_NEAR(j[40], 0.25 * kPathPlayTime, 1e-9);
  for (std::size_t i = 1; i < j.size(); ++i) EXPECT_GT(j[i], j[i - 1]);
}

}  // namespace
}  // namespace nudge

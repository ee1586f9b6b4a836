#include "core/interpolation.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace nudge {
namespace {

Configuration Make(const Eigen::Vector3d& p, double yaw_deg, const Eigen::Vector3d& offset) {
  Configuration c;
  c.robot.position = p;
  c.robot.rotation = RotationFromRpyDeg(0, 0, yaw_deg);
  c.offsets = {offset};
  return c;
}

TEST(Interpolation, TeleportJumpsAtTheFirstStep) {
  const Configuration a = Make({0, 0, 0}, 0, {0, 0, 0});
  const Configuration b = Make({10, 0, 0}, 90, {1, 2, 3});
  const Configuration mid = Interpolate(a, b, 0.25, ObstacleInterpolation::kTeleport);
  EXPECT_NEAR((mid.robot.position - Eigen::Vector3d(2.5, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(mid.robot.rotation.angularDistance(RotationFromRpyDeg(0, 0, 22.5)), 0, 1e-12);
  EXPECT_EQ(mid.offsets[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(Interpolate(a, b, 0.0, ObstacleInterpolation::kTeleport).offsets[0],
            Eigen::Vector3d(0, 0, 0));
}

TEST(Interpolation, LinearMovesOffsetsProportionally) {
  const Configuration a = Make({0, 0, 0}, 0, {0, 0, 0});
  const Configuration b = Make({10, 0, 0}, 0, {1, 2, 3});
  const Configuration mid = Interpolate(a, b, 0.5, ObstacleInterpolation::kLinear);
  EXPECT_NEAR((mid.offsets[0] - Eigen::Vector3d(0.5, 1, 1.5)).norm(), 0, 1e-12);
}

TEST(Interpolation, StepsBoundTheMotionOfEveryRobotPoint) {
  const Configuration a = Make({0, 0, 0}, 0, {0, 0, 0});
  const Configuration b = Make({3, 4, 0}, 90, {0, 0, 0});  // 5 translation, pi/2 rotation
  const double radius = 2.0;
  const double sweep = 5.0 + radius * std::numbers::pi / 2;
  EXPECT_NEAR(MotionSweepBound(a, b, radius, ObstacleInterpolation::kTeleport), sweep, 1e-12);
  const int steps = MotionSteps(a, b, radius, 0.1, ObstacleInterpolation::kTeleport);
  EXPECT_EQ(steps, static_cast<int>(std::ceil(sweep / 0.1)));
  // The claim itself: a robot point at the radius moves at most the resolution per step.
  const Eigen::Vector3d p_R(radius, 0, 0);
  for (int i = 0; i < steps; ++i) {
    const auto c0 = Interpolate(a, b, double(i) / steps, ObstacleInterpolation::kTeleport);
    const auto c1 = Interpolate(a, b, double(i + 1) / steps, ObstacleInterpolation::kTeleport);
    EXPECT_LE(((c1.robot * p_R) - (c0.robot * p_R)).norm(), 0.1 + 1e-12) << "step " << i;
  }
}

TEST(Interpolation, LinearObstacleMotionCountsTowardsTheSweep) {
  const Configuration a = Make({0, 0, 0}, 0, {0, 0, 0});
  const Configuration b = Make({1, 0, 0}, 0, {0, 3, 4});
  EXPECT_NEAR(MotionSweepBound(a, b, 1.0, ObstacleInterpolation::kLinear), 6.0, 1e-12);
  EXPECT_NEAR(MotionSweepBound(a, b, 1.0, ObstacleInterpolation::kTeleport), 1.0, 1e-12);
  EXPECT_EQ(MotionSteps(a, a, 1.0, 0.1, ObstacleInterpolation::kLinear), 1);
}

}  // namespace
}  // namespace nudge

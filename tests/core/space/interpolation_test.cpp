#include "core/space/interpolation.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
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
  const std::int64_t steps = MotionSteps(a, b, radius, 0.1, ObstacleInterpolation::kTeleport);
  EXPECT_EQ(steps, static_cast<std::int64_t>(std::ceil(sweep / 0.1)));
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

TEST(Interpolation, StepsForCountsUpToTheLimitExactly) {
  EXPECT_EQ(StepsFor(0.0, 0.1), 1);
  EXPECT_EQ(StepsFor(2.5, 1.0), 3);
  // Powers of two: the ratios are exact.
  EXPECT_EQ(StepsFor(static_cast<double>(kMaxMotionPoses) / 4.0, 0.25), kMaxMotionPoses);
  EXPECT_EQ(StepsFor(static_cast<double>(kMaxMotionPoses) / 4.0 + 0.25, 0.25), kMaxMotionPoses + 1);
}

TEST(Interpolation, StepsBeyondTheLimitNeverWrapToOneStep) {
  // The numbers: 10 mm at 1e-9 is 1e10 poses, 10 mm at 1e-12 is 1e13; an int cast
  // made them INT_MIN, and max(1, INT_MIN) one step: only the end pose was checked.
  for (const double resolution : {1e-9, 1e-12, 1e-300})
    EXPECT_EQ(StepsFor(10.0, resolution), kMaxMotionPoses + 1) << resolution;
  // Past 2^31 and past 2^63 alike.
  EXPECT_EQ(StepsFor(static_cast<double>(INT_MAX) * 2.0, 1.0), kMaxMotionPoses + 1);
  EXPECT_EQ(StepsFor(1e30, 1.0), kMaxMotionPoses + 1);
  // Not finite ratios: inf / x, x / 0, 0 / 0 and inf / inf (NaN).
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(StepsFor(inf, 1.0), kMaxMotionPoses + 1);
  EXPECT_EQ(StepsFor(1.0, 0.0), kMaxMotionPoses + 1);
  EXPECT_EQ(StepsFor(0.0, 0.0), kMaxMotionPoses + 1);
  EXPECT_EQ(StepsFor(inf, inf), kMaxMotionPoses + 1);
}

TEST(Interpolation, TheTenTimesFinerReverificationHitsTheLimitFirst) {
  // A motion within the limit at the planner's resolution but not at a tenth of it: the
  // count at the finer resolution must say so (it wrapped the same way before).
  const Configuration a = Make({0, 0, 0}, 0, {0, 0, 0});
  const double length = static_cast<double>(kMaxMotionPoses) / 4.0;  // exact, as its square
  const Configuration b = Make({0, 0, length}, 0, {0, 0, 0});
  const double resolution = 0.25;
  EXPECT_EQ(MotionSteps(a, b, 1.0, resolution, ObstacleInterpolation::kTeleport), kMaxMotionPoses);
  EXPECT_EQ(MotionSteps(a, b, 1.0, resolution / 10.0, ObstacleInterpolation::kTeleport), kMaxMotionPoses + 1);
  // The unit cube from z = -5 to z = 5 at 1e-9, and at its 10x re-verification.
  const Configuration low = Make({0, 0, -5}, 0, {0, 0, 0});
  const Configuration high = Make({0, 0, 5}, 0, {0, 0, 0});
  EXPECT_EQ(MotionSteps(low, high, std::sqrt(0.75), 1e-9, ObstacleInterpolation::kTeleport), kMaxMotionPoses + 1);
  EXPECT_EQ(MotionSteps(low, high, std::sqrt(0.75), 1e-10, ObstacleInterpolation::kTeleport), kMaxMotionPoses + 1);
  // With linear obstacle interpolation the offsets' change counts: 2 * play of 1e3 at 1e-6.
  const Configuration pa = Make({0, 0, 0}, 0, {0, 0, -1e3});
  const Configuration pb = Make({0, 0, 0}, 0, {0, 0, 1e3});
  EXPECT_EQ(MotionSteps(pa, pb, 1.0, 1e-6, ObstacleInterpolation::kLinear), kMaxMotionPoses + 1);
  EXPECT_EQ(MotionSteps(pa, pb, 1.0, 1e-6, ObstacleInterpolation::kTeleport), 1);
}

}  // namespace
}  // namespace nudge

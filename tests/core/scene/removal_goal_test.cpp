// The removal region (core/scene/removal_goal.h) against boxes computed by hand: the robot
// is the box [-1, 1]^3 about its reference point; part A is [0, 10]^3, part B
// [20, 30] x [0, 10] x [0, 10]; margin 0.5 unless said otherwise.

#include "core/scene/removal_goal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/util/rng.h"

namespace nudge {
namespace {

Aabb Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Aabb b;
  b.Extend(lo);
  b.Extend(hi);
  return b;
}

const Aabb kRobot = Box({-1, -1, -1}, {1, 1, 1});
const Aabb kPartA = Box({0, 0, 0}, {10, 10, 10});
const Aabb kPartB = Box({20, 0, 0}, {30, 10, 10});
const Eigen::Vector3d kBoundsMin(-50, -50, -50);
const Eigen::Vector3d kBoundsMax(50, 50, 50);

Pose At(double x, double y, double z, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Pose p;
  p.position = {x, y, z};
  p.rotation = q;
  return p;
}

RemovalGoal Goal(std::optional<Eigen::Vector3d> direction, double margin = 0.5) {
  RemovalGoal g;
  g.direction = direction;
  g.margin = margin;
  return g;
}

RemovalRegion Region(const RemovalGoal& goal, const Eigen::Vector3d& bounds_max = kBoundsMax) {
  return RemovalRegion(goal, kRobot, {kPartA, kPartB}, kBoundsMin, bounds_max);
}

const Eigen::Quaterniond kTurn45z(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()));

TEST(RemovalRegion, AlongADirectionTheRobotsBoxMustLieBeyondTheAssemblyByTheMargin) {
  const RemovalRegion up = Region(Goal(Eigen::Vector3d::UnitZ()));
  // The assembly's top is z = 10: the robot's bottom (z - 1) must be >= 10.5.
  EXPECT_TRUE(up.Contains(At(5, 5, 11.5)));
  EXPECT_TRUE(up.Contains(At(-40, 40, 12)));  // anywhere sideways
  EXPECT_FALSE(up.Contains(At(5, 5, 11.49)));
  EXPECT_FALSE(up.Contains(At(15, 5, 5)));    // between the parts is not beyond them
  EXPECT_FALSE(up.Contains(At(5, 5, 60)));    // outside the bounds
  // Turned 90 deg about x, the box is the same; turned 45 deg about x it reaches sqrt(2) down.
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(up.Contains(At(5, 5, 11.5, tilt)));
  EXPECT_TRUE(up.Contains(At(5, 5, 10.5 + std::sqrt(2.0) + 1e-9, tilt)));
}

TEST(RemovalRegion, AnObliqueDirectionUsesTheBoxesExtentAlongIt) {
  const Eigen::Vector3d d = Eigen::Vector3d(1, 1, 0).normalized();
  const RemovalRegion out = Region(Goal(d));
  // max of d.x over the parts: B's corner (30, 10): 40 / sqrt 2; the robot's min: (x + y - 2) / sqrt 2.
  const double needed = 40 / std::sqrt(2.0) + 0.5;
  const double x = (needed * std::sqrt(2.0) + 2) / 2;  // x = y on the boundary
  EXPECT_TRUE(out.Contains(At(x + 1e-9, x + 1e-9, 0)));
  EXPECT_FALSE(out.Contains(At(x - 1e-6, x - 1e-6, 0)));
}

TEST(RemovalRegion, WithoutADirectionTheRobotsBoxMustBeApartFromEveryPartsBox) {
  const RemovalRegion any = Region(Goal(std::nullopt));
  EXPECT_TRUE(any.Contains(At(15, 5, 5)));    // x in [14, 16]: 4 from A and from B
  EXPECT_TRUE(any.Contains(At(11.5, 5, 5)));  // exactly the margin from A
  EXPECT_FALSE(any.Contains(At(11.4, 5, 5)));
  EXPECT_FALSE(any.Contains(At(5, 5, 5)));    // inside A
  EXPECT_TRUE(any.Contains(At(5, 5, -1.5)));  // below A, in its footprint
  // Turned 45 deg about z, the box's half width is sqrt 2.
  EXPECT_TRUE(any.Contains(At(15, 5, 5, kTurn45z)));
  EXPECT_FALSE(any.Contains(At(11.8, 5, 5, kTurn45z)));
  EXPECT_TRUE(any.Contains(At(10.5 + std::sqrt(2.0) + 1e-9, 5, 5, kTurn45z)));
}

TEST(RemovalRegion, TowardsMovesThePoseTheShortestWayIntoTheRegion) {
  const RemovalRegion up = Region(Goal(Eigen::Vector3d::UnitZ()));
  const std::optional<Pose> lifted = up.Towards(At(5, 5, 5));
  ASSERT_TRUE(lifted.has_value());
  EXPECT_TRUE(up.Contains(*lifted));
  EXPECT_NEAR(lifted->position.z(), 11.5, 1e-5);
  EXPECT_EQ(lifted->position.x(), 5.0);
  EXPECT_EQ(lifted->position.y(), 5.0);
  // Already inside: unchanged.
  EXPECT_EQ(up.Towards(At(0, 0, 20))->position, Eigen::Vector3d(0, 0, 20));
  // Bounds ending at z = 11: no way up.
  EXPECT_FALSE(Region(Goal(Eigen::Vector3d::UnitZ()), {50, 50, 11}).Towards(At(5, 5, 5)).has_value());

  // Any direction, from the middle of A: past the assembly's box [0, 30] x [0, 10]^2 along
  // -x, +-y or +-z is 6.5 each, along +x 26.5; the first of the shortest, -x, is taken.
  const RemovalRegion any = Region(Goal(std::nullopt));
  const std::optional<Pose> out = any.Towards(At(5, 5, 5));
  ASSERT_TRUE(out.has_value());
  EXPECT_TRUE(any.Contains(*out));
  EXPECT_NEAR((out->position - Eigen::Vector3d(5, 5, 5)).norm(), 6.5, 1e-5);
  EXPECT_NEAR(out->position.x(), -1.5, 1e-5);
}

TEST(RemovalRegion, SamplesLieInTheRegionWithTheRotationAsked) {
  Rng rng(7);
  for (const auto& goal : {Goal(Eigen::Vector3d::UnitZ()), Goal(std::nullopt), Goal(-Eigen::Vector3d::UnitY())}) {
    const RemovalRegion region = Region(goal);
    for (int i = 0; i < 50; ++i) {
      const std::optional<Pose> p = region.Sample(rng, kTurn45z);
      ASSERT_TRUE(p.has_value());
      EXPECT_TRUE(region.Contains(*p));
      EXPECT_TRUE(p->rotation.isApprox(kTurn45z));
    }
  }
}

TEST(RemovalRegion, TheDefaultMarginIsATenthOfTheRobotsDiagonal) {
  EXPECT_NEAR(RemovalRegion::DefaultMargin(kRobot), 0.2 * std::sqrt(3.0), 1e-15);
  RemovalGoal g;
  const RemovalRegion region(g, kRobot, {kPartA}, kBoundsMin, kBoundsMax);
  EXPECT_NEAR(region.Margin(), 0.2 * std::sqrt(3.0), 1e-15);
}

}  // namespace
}  // namespace nudge

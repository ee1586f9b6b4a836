// The retraction walk (core/plan/retraction.h) on a scene of balls whose answers are exact
// (tests/core/sphere_checker.h): the robot is the unit ball, a passive ball of radius 2 sits at
// the origin, so the robot's position is free exactly outside the sphere of radius 3. A node
// just outside it on the -x side, a shot behind it at +x: the straight motion stops at once,
// and the walk must slide along the sphere to get nearer.

#include "core/plan/retraction.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/core/sphere_checker.h"

namespace nudge {
namespace {

using testing::SphereChecker;
using testing::SphereScene;

struct BallSetup {
  Scene scene;
  ConfigSpace space;
  SphereChecker checker;
  Extender extender;

  BallSetup()
      : scene(Bounded(SphereScene(1.0, {{{0, 0, 0}, 2.0}}))),
        space(ConfigSpace::FromScene(scene, PlannerOptions{})),
        checker(scene, CheckerOptions{}, false),
        extender(space, checker, ExtendKind::kManhattanWithRobot, 10.0, 0.05) {}

  static Scene Bounded(Scene s) {
    s.bounds.min = Eigen::Vector3d(-10, -10, -10);
    s.bounds.max = Eigen::Vector3d(10, 10, 10);
    return s;
  }
};

Configuration At(const ConfigSpace& space, const Eigen::Vector3d& p) {
  Pose pose;
  pose.position = p;
  return space.AtRest(pose);
}

TEST(Retraction, TurnsAboutTheRobotsCentreNotItsOrigin) {
  const BallSetup b;
  const Eigen::Vector3d centre(3.0, 0.0, 0.0);  // the body's centre, 3 from the origin
  const Retraction retraction(b.space, centre, 1.0);
  Configuration q = At(b.space, Eigen::Vector3d(1, 2, 3));
  q.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d turn(0.0, 0.0, 0.2);
  const Configuration t = retraction.TurnedAboutCentre(q, turn, Eigen::Vector3d::Zero());
  // The centre stays where it was; the origin swings on a circle of radius 3 about it.
  const Eigen::Vector3d before = q.robot.position + q.robot.rotation * centre;
  const Eigen::Vector3d after = t.robot.position + t.robot.rotation * centre;
  EXPECT_NEAR((after - before).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.robot.position - after).norm(), 3.0, 1e-12);
  // The turn is about the world z axis by 2 atan(0.1) (SmallRotation's angle for |v| = 0.2).
  const Eigen::AngleAxisd delta(t.robot.rotation * q.robot.rotation.inverse());
  EXPECT_NEAR(std::abs(delta.angle()), 2.0 * std::atan(0.1), 1e-12);
  EXPECT_NEAR(std::abs(delta.axis().z()), 1.0, 1e-12);
  // A move shifts the centre by exactly that much.
  const Configuration m = retraction.TurnedAboutCentre(q, turn, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR((m.robot.position + m.robot.rotation * centre - before - Eigen::Vector3d(0.5, 0, 0)).norm(), 0.0,
              1e-12);
}

TEST(Retraction, WalksAlongTheBoundaryNearerTheShotOnFreeEdges) {
  BallSetup b;
  const Configuration node = At(b.space, Eigen::Vector3d(-3.01, 0.3, 0.0));
  const Configuration shot = At(b.space, Eigen::Vector3d(4.0, 0.0, 0.0));
  ASSERT_FALSE(b.checker.InCollision(node));
  ASSERT_FALSE(b.extender.CheckSegment(node, shot).free);  // the ball is in the way
  SearchTree tree(b.space, TreeDirection::kForward, node);
  const Retraction retraction(b.space, Eigen::Vector3d::Zero(), 1.0);
  Rng rng(11);
  std::uint64_t checks = 0;
  std::size_t last = 0;
  const int added = retraction.Walk(b.extender, tree, 0, shot, rng, checks, last);
  ASSERT_GT(added, 0);
  EXPECT_EQ(tree.Size(), static_cast<std::size_t>(1 + added));
  EXPECT_EQ(last, tree.Size() - 1);
  EXPECT_GE(checks, static_cast<std::uint64_t>(added));
  double previous = b.space.RobotDistance(node, shot);
  for (std::size_t i = 1; i < tree.Size(); ++i) {
    const std::size_t parent = tree.Parent(i);
    EXPECT_TRUE(b.checker.CheckMotion(tree.At(parent), tree.At(i), ObstacleInterpolation::kTeleport, 0.05).free);
    const double d = b.space.RobotDistance(tree.At(i), shot);
    EXPECT_LT(d, previous) << "node " << i;  // each step gets nearer
    previous = d;
    EXPECT_GT(tree.At(i).robot.position.norm(), 3.0);  // outside the ball's sphere
  }
}

TEST(Retraction, WalksABackwardTreeWithEdgesFreeTheWayThePathRunsThem) {
  BallSetup b;
  const Configuration node = At(b.space, Eigen::Vector3d(-3.01, 0.3, 0.0));
  const Configuration shot = At(b.space, Eigen::Vector3d(4.0, 0.0, 0.0));
  SearchTree tree(b.space, TreeDirection::kBackward, node);
  const Retraction retraction(b.space, Eigen::Vector3d::Zero(), 1.0);
  Rng rng(11);
  std::uint64_t checks = 0;
  std::size_t last = 0;
  ASSERT_GT(retraction.Walk(b.extender, tree, 0, shot, rng, checks, last), 0);
  EXPECT_LT(b.space.RobotDistance(tree.At(last), shot), b.space.RobotDistance(node, shot));
  // A backward tree's path runs child -> parent.
  for (std::size_t i = 1; i < tree.Size(); ++i)
    EXPECT_TRUE(b.checker.CheckMotion(tree.At(i), tree.At(tree.Parent(i)), ObstacleInterpolation::kTeleport, 0.05).free);
}

}  // namespace
}  // namespace nudge

// MovedScene (core/scene/scene_motion.h): the whole world moved by one rigid motion. What
// must hold is what the collision checker sees: a robot pose touches a part in the scene
// exactly when the moved pose touches it in the moved scene (the real Bullet checker, at
// poses near the contact on both sides); and the bounds contain the moved bounds' corners.

#include "core/scene/scene_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/util/rng.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::BoxPart;
using testing::BoxScene;

Pose Motion(double roll, double pitch, double yaw, const Eigen::Vector3d& t) {
  Pose X;
  X.rotation = RotationFromRpyDeg(roll, pitch, yaw);
  X.position = t;
  return X;
}

Scene TwoBoxes() {
  Scene s = BoxScene({1, 1, 1}, {BoxPart("wall", {2, -3, -3}, {3, 3, 3}), BoxPart("pin", {-3, 2, -1}, {-2, 2.5, 1}, 0.5)},
                     {-5, -5, -5}, {5, 5, 5});
  s.parts[0].pose.rotation = RotationFromRpyDeg(0, 0, 10);  // a part with a pose of its own
  s.robot.start.position = {0, 0, 0};
  s.robot.goal.position = {0, -3, 0};
  return s;
}

TEST(MovedScene, APoseTouchesAPartExactlyWhenTheMovedPoseTouchesItInTheMovedScene) {
  const Scene scene = TwoBoxes();
  const Pose X = Motion(23, -37, 51, {7, -3, 11});
  const Scene moved = MovedScene(scene, X);
  const auto checker = collision::MakeBulletChecker(scene);
  const auto moved_checker = collision::MakeBulletChecker(moved);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const ConfigSpace moved_space = ConfigSpace::FromScene(moved, PlannerOptions{});
  Rng rng(3);
  int touching = 0, free = 0;
  for (int i = 0; i < 400; ++i) {
    Pose p;
    p.position = Eigen::Vector3d(rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 2.0), rng.Uniform(-1, 1));
    p.rotation = rng.UniformRotation();
    const bool hit = checker->InCollision(space.AtRest(p));
    EXPECT_EQ(moved_checker->InCollision(moved_space.AtRest(X * p)), hit) << "pose " << i;
    (hit ? touching : free) += 1;
  }
  EXPECT_GT(touching, 40);  // both answers are exercised
  EXPECT_GT(free, 40);
  EXPECT_TRUE(moved.robot.start.position.isApprox(X * scene.robot.start.position));
  EXPECT_TRUE(moved.robot.start.rotation.isApprox(X.rotation * scene.robot.start.rotation));
  EXPECT_TRUE(moved.robot.goal.position.isApprox(X * scene.robot.goal.position));
  EXPECT_TRUE(moved.parts[0].pose.rotation.isApprox(X.rotation * scene.parts[0].pose.rotation));
  EXPECT_EQ(moved.name, "boxes moved");
}

TEST(MovedScene, BoundsAreTheBoxOfTheMovedBoundsAndDefaultBoundsAreRecomputed) {
  Scene scene = TwoBoxes();
  const Pose X = Motion(23, -37, 51, {7, -3, 11});
  const Scene moved = MovedScene(scene, X);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d c = X * Eigen::Vector3d(corner & 1 ? 5 : -5, corner & 2 ? 5 : -5, corner & 4 ? 5 : -5);
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(moved.bounds.min[a], c[a] + 1e-12);
      EXPECT_GE(moved.bounds.max[a], c[a] - 1e-12);
    }
  }
  // A quarter turn maps the box onto a box: the moved bounds are exactly it.
  const Scene quarter = MovedScene(scene, Motion(90, 0, 0, {1, 0, 0}));
  EXPECT_TRUE(quarter.bounds.min.isApprox(Eigen::Vector3d(-4, -5, -5), 1e-12)) << quarter.bounds.min.transpose();
  EXPECT_TRUE(quarter.bounds.max.isApprox(Eigen::Vector3d(6, 5, 5), 1e-12)) << quarter.bounds.max.transpose();
  // Bounds not from the file: the format's default of the moved scene.
  scene.bounds.from_file = false;
  scene.bounds = DefaultBounds(scene);
  scene.bounds.from_file = false;
  const Scene moved_default = MovedScene(scene, X);
  const Bounds expected = DefaultBounds(moved_default);
  EXPECT_TRUE(moved_default.bounds.min.isApprox(expected.min));
  EXPECT_TRUE(moved_default.bounds.max.isApprox(expected.max));
  EXPECT_FALSE(moved_default.bounds.from_file);
}

TEST(MovedScene, ARemovalDirectionTurnsWithTheWorldAndTheIdentityChangesNothing) {
  Scene scene = TwoBoxes();
  scene.removal = RemovalGoal{Eigen::Vector3d::UnitZ(), std::nullopt, std::nullopt};
  const Pose X = Motion(90, 0, 0, {0, 0, 0});
  const Scene moved = MovedScene(scene, X);
  ASSERT_TRUE(moved.removal && moved.removal->direction);
  EXPECT_TRUE(moved.removal->direction->isApprox(Eigen::Vector3d(0, -1, 0), 1e-12)) << moved.removal->direction->transpose();
  const Scene same = MovedScene(scene, Pose::Identity());
  EXPECT_EQ(same.name, scene.name);
  EXPECT_TRUE(same.bounds.min.isApprox(scene.bounds.min) && same.bounds.max.isApprox(scene.bounds.max));
}

}  // namespace
}  // namespace nudge

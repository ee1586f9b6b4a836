// The interface's own logic on an analytic sphere checker: motion stepping, the first
// contact pose, clearance skipping giving the same answer, teleported offsets, and the
// input checks.

#include <gtest/gtest.h>

#include <random>

#include "core/interpolation.h"
#include "tests/core/sphere_checker.h"

namespace nudge {
namespace {

using testing::SphereChecker;
using testing::SphereScene;

Configuration At(double x, double y = 0, double z = 0, std::vector<Eigen::Vector3d> offsets = {}) {
  Configuration c;
  c.robot.position = {x, y, z};
  c.offsets = std::move(offsets);
  return c;
}

TEST(CollisionChecker, FirstContactPoseAlongALine) {
  // Robot ball of radius 1 from x = 0 to x = 10, a ball of radius 1 at x = 8.05: touched
  // once the robot passes x = 6.05; poses x_k = 0.1 k, so k = 61 is the first contact.
  const Scene scene = SphereScene(1.0, {{{8.05, 0, 0}, 1.0}});
  for (bool clearance : {false, true}) {
    SphereChecker checker(scene, {}, clearance);
    const MotionCheck m = checker.CheckMotion(At(0), At(10), ObstacleInterpolation::kTeleport, 0.1);
    EXPECT_EQ(m.steps, 100);
    EXPECT_FALSE(m.free);
    EXPECT_NEAR(m.contact_fraction, 0.61, 1e-12);
    EXPECT_NEAR(m.last_free_fraction, 0.60, 1e-12);
    EXPECT_NEAR(m.last_free.robot.position.x(), 6.0, 1e-12);
    EXPECT_EQ(m.contacts.passive, (std::vector<std::size_t>{0}));
    if (clearance) {
      // From x = 0.1 the clearance 5.95 proves poses up to x = 6.0 free in one query.
      EXPECT_LE(m.poses_checked, 5);
    } else {
      EXPECT_EQ(m.poses_checked, 61);
    }
  }
}

TEST(CollisionChecker, SkippingNeverChangesTheAnswer) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<std::pair<Eigen::Vector3d, double>> balls;
  for (int i = 0; i < 12; ++i) balls.push_back({{u(rng), u(rng), u(rng)}, 0.5 + 0.1 * i});
  const Scene scene = SphereScene(0.7, balls);
  SphereChecker plain(scene, {}, false), skipping(scene, {}, true);
  int contacts = 0;
  long checked_plain = 0, checked_skip = 0;
  for (int m = 0; m < 2000; ++m) {
    Configuration from = At(u(rng), u(rng), u(rng)), to = At(u(rng), u(rng), u(rng));
    from.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), Eigen::Vector3d(1, 2, 3).normalized()));
    to.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), Eigen::Vector3d(-1, 0, 3).normalized()));
    const MotionCheck a = plain.CheckMotion(from, to, ObstacleInterpolation::kTeleport, 0.05);
    const MotionCheck b = skipping.CheckMotion(from, to, ObstacleInterpolation::kTeleport, 0.05);
    ASSERT_EQ(a.free, b.free) << m;
    ASSERT_EQ(a.contact_fraction, b.contact_fraction) << m;
    ASSERT_EQ(a.contacts, b.contacts) << m;
    contacts += !a.free;
    checked_plain += a.poses_checked;
    checked_skip += b.poses_checked;
  }
  EXPECT_GT(contacts, 200);
  EXPECT_LT(contacts, 1900);
  EXPECT_LT(checked_skip * 5, checked_plain);
}

TEST(CollisionChecker, TeleportedOffsetsApplyFromTheFirstPose) {
  // An active ball (play 5) teleports next to the robot's path.
  const Scene scene = SphereScene(1.0, {{{5, 0, 0}, 1.0}}, {5.0});
  SphereChecker checker(scene, {}, true);
  const Configuration from = At(0, 0, 0, {Eigen::Vector3d::Zero()});
  const Configuration to = At(0, 1, 0, {Eigen::Vector3d(-4.9, 0, 0)});
  const MotionCheck m = checker.CheckMotion(from, to, ObstacleInterpolation::kTeleport, 0.1);
  // The ball is at x = 0.1 from the first pose on: centres 0.1 apart, contact at k = 1.
  EXPECT_FALSE(m.free);
  EXPECT_NEAR(m.contact_fraction, 0.1, 1e-12);
  EXPECT_EQ(m.last_free_fraction, 0.0);
  EXPECT_EQ(m.last_free.offsets[0], Eigen::Vector3d::Zero());  // `from` itself
  EXPECT_EQ(m.contacts.active, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(m.contacts.OnlyActive());
}

TEST(CollisionChecker, ContactToleranceDefaultsToABillionthOfTheSceneSize) {
  const Scene scene = SphereScene(1.0, {{{10, 0, 0}, 1.0}});
  SphereChecker checker(scene, {}, false);
  EXPECT_NEAR(checker.ContactTolerance(), 1e-9 * SceneSize(scene), 1e-18);
  CheckerOptions exact;
  exact.contact_tolerance = 0.0;
  SphereChecker zero(scene, exact, false);
  EXPECT_EQ(zero.ContactTolerance(), 0.0);
  // Touching balls: contact with the default tolerance.
  EXPECT_TRUE(checker.InCollision(At(8.0)));
  EXPECT_FALSE(checker.InCollision(At(8.0 - 1e-6)));
}

TEST(CollisionCheckerDeathTest, WrongOffsetCountAborts) {
  const Scene scene = SphereScene(1.0, {{{5, 0, 0}, 1.0}}, {1.0});
  SphereChecker checker(scene, {}, false);
  EXPECT_DEATH(checker.InCollision(At(0)), "number of offsets");
  Configuration bad = At(0, 0, 0, {Eigen::Vector3d::Zero()});
  bad.robot.rotation.coeffs() << 0.5, 0, 0, 0;
  EXPECT_DEATH(checker.InCollision(bad), "unit quaternion");
  EXPECT_DEATH(checker.CheckMotion(At(0, 0, 0, {Eigen::Vector3d::Zero()}),
                                   At(1, 0, 0, {Eigen::Vector3d::Zero()}),
                                   ObstacleInterpolation::kTeleport, 0.0),
               "resolution");
  EXPECT_DEATH(checker.TouchesPart(At(0, 0, 0, {Eigen::Vector3d::Zero()}), 3), "out of range");
}

}  // namespace
}  // namespace nudge

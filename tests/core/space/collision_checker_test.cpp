// The interface's own logic on an analytic sphere checker: motion stepping, the first
// contact pose, clearance skipping giving the same answer, teleported offsets, and the
// input checks.

#include <gtest/gtest.h>

#include <random>

#include "core/space/interpolation.h"
#include "tests/core/sphere_checker.h"

namespace nudge {
namespace {

using testing::SphereChecker;
using testing::SphereScene;

bool SameConfigurationValues(const Configuration& a, const Configuration& b) {
  return a.robot.position == b.robot.position &&
         a.robot.rotation.coeffs() == b.robot.rotation.coeffs() && a.offsets == b.offsets;
}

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
  // The ball is at x = 0.1 from t -> 0+ on: centres 0.1 apart already at the jump pose
  // (the robot still at `from`), so the contact is reported there, at fraction 0.
  EXPECT_FALSE(m.free);
  EXPECT_EQ(m.contact_fraction, 0.0);
  EXPECT_EQ(m.last_free_fraction, 0.0);
  EXPECT_EQ(m.last_free.offsets[0], Eigen::Vector3d::Zero());  // `from` itself
  EXPECT_EQ(m.contacts.active, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(m.contacts.OnlyActive());
}

// The jump pose (the robot still at `from`, the parts at `to`'s offsets) is a pose of the
// teleported motion that no t = k / n equals: here it is the only one in contact. The
// robot (radius 1) leaves x = 0 towards x = -5; the active ball (radius 1, at x = 3, play
// 2) jumps to x = 1.8: 1.8 from the robot's start (touching, 1.8 < 2), but already 2.3
// from its first discrete pose x = -0.5 (resolution 0.5).
TEST(CollisionChecker, TheJumpPoseOfATeleportedMotionIsChecked) {
  const Scene scene = SphereScene(1.0, {{{3, 0, 0}, 1.0}}, {2.0});
  for (bool clearance : {false, true}) {
    SCOPED_TRACE(clearance ? "with clearance" : "plain");
    SphereChecker checker(scene, {}, clearance);
    const Configuration from = At(0, 0, 0, {Eigen::Vector3d::Zero()});
    const Configuration to = At(-5, 0, 0, {Eigen::Vector3d(-1.2, 0, 0)});
    ASSERT_TRUE(HasJumpPose(from, to, ObstacleInterpolation::kTeleport));
    const Configuration jump = JumpPose(from, to);
    EXPECT_EQ(jump.robot.position, from.robot.position);
    EXPECT_EQ(jump.offsets[0], to.offsets[0]);
    ASSERT_TRUE(checker.InCollision(jump));
    // Every pose t = k / 10 is free: the robot moves away faster than the ball is near.
    for (int k = 1; k <= 10; ++k)
      ASSERT_FALSE(checker.InCollision(Interpolate(from, to, k / 10.0, ObstacleInterpolation::kTeleport))) << k;

    const MotionCheck m = checker.CheckMotion(from, to, ObstacleInterpolation::kTeleport, 0.5);
    EXPECT_EQ(m.steps, 10);
    EXPECT_FALSE(m.free);
    EXPECT_EQ(m.contact_fraction, 0.0);
    EXPECT_EQ(m.last_free_fraction, 0.0);
    EXPECT_TRUE(SameConfigurationValues(m.last_free, from));
    EXPECT_EQ(m.contacts.active, (std::vector<std::size_t>{0}));
    EXPECT_EQ(m.poses_checked, 1);

    // Linear interpolation has no jump pose: the ball slides out with the robot leaving.
    EXPECT_FALSE(HasJumpPose(from, to, ObstacleInterpolation::kLinear));
    EXPECT_TRUE(checker.CheckMotion(from, to, ObstacleInterpolation::kLinear, 0.5).free);
    // Nor does a teleported motion whose offsets stay, or whose robot stands still (its
    // pose t = 1 is the jump pose).
    Configuration stay = to;
    stay.offsets = from.offsets;
    EXPECT_FALSE(HasJumpPose(from, stay, ObstacleInterpolation::kTeleport));
    Configuration still = from;
    still.offsets = to.offsets;
    EXPECT_FALSE(HasJumpPose(from, still, ObstacleInterpolation::kTeleport));
    const MotionCheck s = checker.CheckMotion(from, still, ObstacleInterpolation::kTeleport, 0.5);
    EXPECT_FALSE(s.free);
    EXPECT_EQ(s.contact_fraction, 1.0);
    EXPECT_EQ(s.poses_checked, 1);
  }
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

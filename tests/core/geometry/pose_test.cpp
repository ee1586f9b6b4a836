// Tests of core/geometry/pose.cpp against rotation matrices computed by hand: each rotation form of
// the scene format, composition, inverse and the rpy round trip.

#include "core/geometry/pose.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace nudge {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

Eigen::Matrix3d Matrix(double a00, double a01, double a02, double a10, double a11, double a12,
                       double a20, double a21, double a22) {
  Eigen::Matrix3d m;
  m << a00, a01, a02,
       a10, a11, a12,
       a20, a21, a22;
  return m;
}

// Elementary rotations written out (right-handed, counter-clockwise looking down the axis).
Eigen::Matrix3d Rx(double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  return Matrix(1, 0, 0, 0, c, -s, 0, s, c);
}
Eigen::Matrix3d Ry(double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  return Matrix(c, 0, s, 0, 1, 0, -s, 0, c);
}
Eigen::Matrix3d Rz(double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  return Matrix(c, -s, 0, s, c, 0, 0, 0, 1);
}

#define EXPECT_MATRIX_NEAR(actual, expected)                                        \
  EXPECT_TRUE(((actual) - (expected)).cwiseAbs().maxCoeff() < 1e-12)               \
      << "actual:\n" << (actual) << "\nexpected:\n" << (expected)
#define EXPECT_VECTOR_NEAR(actual, expected)                                        \
  EXPECT_TRUE(((actual) - (expected)).cwiseAbs().maxCoeff() < 1e-12)               \
      << "actual: " << (actual).transpose() << "\nexpected: " << (expected).transpose()

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

TEST(PoseTest, RollOf90MapsYToZ) {
  const Eigen::Quaterniond q = RotationFromRpyDeg(90, 0, 0);
  EXPECT_NEAR(q.norm(), 1.0, kTol);
  EXPECT_VECTOR_NEAR(q * kY, kZ);
  EXPECT_VECTOR_NEAR(q * kZ, Eigen::Vector3d(-kY));
  EXPECT_VECTOR_NEAR(q * kX, kX);
}

TEST(PoseTest, PitchOf90MapsZToX) {
  const Eigen::Quaterniond q = RotationFromRpyDeg(0, 90, 0);
  EXPECT_VECTOR_NEAR(q * kZ, kX);
  EXPECT_VECTOR_NEAR(q * kX, Eigen::Vector3d(-kZ));
}

TEST(PoseTest, YawOf90MapsXToY) {
  const Eigen::Quaterniond q = RotationFromRpyDeg(0, 0, 90);
  EXPECT_VECTOR_NEAR(q * kX, kY);
  EXPECT_VECTOR_NEAR(q * kY, Eigen::Vector3d(-kX));
  EXPECT_MATRIX_NEAR(q.toRotationMatrix(), Matrix(0, -1, 0, 1, 0, 0, 0, 0, 1));
}

TEST(PoseTest, RpyAppliesRollThenPitchThenYaw) {
  // R = Rz(0) Ry(90) Rx(90): roll first takes y to z, then pitch takes z to x.
  // The other order, Rx(90) Ry(90), would take y to z.
  const Eigen::Quaterniond q = RotationFromRpyDeg(90, 90, 0);
  EXPECT_VECTOR_NEAR(q * kY, kX);
}

TEST(PoseTest, CombinedRpyEqualsTheExplicitProduct) {
  const double roll = 30, pitch = 45, yaw = 60;
  const Eigen::Matrix3d R = RotationFromRpyDeg(roll, pitch, yaw).toRotationMatrix();
  EXPECT_MATRIX_NEAR(R, Eigen::Matrix3d(Rz(yaw) * Ry(pitch) * Rx(roll)));

  // The same product multiplied out by hand (the ZYX Euler formula).
  const double cr = std::cos(roll * kPi / 180), sr = std::sin(roll * kPi / 180);
  const double cp = std::cos(pitch * kPi / 180), sp = std::sin(pitch * kPi / 180);
  const double cy = std::cos(yaw * kPi / 180), sy = std::sin(yaw * kPi / 180);
  const Eigen::Matrix3d by_hand = Matrix(cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                                         sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                                         -sp, cp * sr, cp * cr);
  EXPECT_MATRIX_NEAR(R, by_hand);
  // With the numbers: cos 30 = sqrt(3)/2, cos 45 = sqrt(2)/2, cos 60 = 1/2.
  EXPECT_NEAR(R(2, 0), -std::sqrt(2.0) / 2, kTol);
  EXPECT_NEAR(R(0, 0), 0.5 * std::sqrt(2.0) / 2, kTol);
  EXPECT_NEAR(R(2, 2), std::sqrt(2.0) / 2 * std::sqrt(3.0) / 2, kTol);
}

TEST(PoseTest, AxisAngleAboutDiagonalBy120PermutesAxes) {
  const Eigen::Quaterniond q = RotationFromAxisAngle(Eigen::Vector3d(1, 1, 1), 2 * kPi / 3);
  EXPECT_NEAR(q.norm(), 1.0, kTol);
  EXPECT_VECTOR_NEAR(q * kX, kY);
  EXPECT_VECTOR_NEAR(q * kY, kZ);
  EXPECT_VECTOR_NEAR(q * kZ, kX);
  // The axis is normalised: a longer axis gives the same rotation.
  const Eigen::Quaterniond q5 = RotationFromAxisAngle(Eigen::Vector3d(5, 5, 5), 2 * kPi / 3);
  EXPECT_MATRIX_NEAR(q5.toRotationMatrix(), q.toRotationMatrix());
}

TEST(PoseTest, AxisAngleAboutZIsAYaw) {
  const Eigen::Quaterniond q = RotationFromAxisAngle(Eigen::Vector3d(0, 0, 2), kPi / 2);
  EXPECT_MATRIX_NEAR(q.toRotationMatrix(), Matrix(0, -1, 0, 1, 0, 0, 0, 0, 1));
  const Eigen::Quaterniond neg = RotationFromAxisAngle(Eigen::Vector3d(0, 0, -1), kPi / 2);
  EXPECT_MATRIX_NEAR(neg.toRotationMatrix(), Matrix(0, 1, 0, -1, 0, 0, 0, 0, 1));
}

TEST(PoseTest, QuaternionIsNormalised) {
  const Eigen::Quaterniond identity = RotationFromWxyz(2, 0, 0, 0);
  EXPECT_NEAR(identity.norm(), 1.0, kTol);
  EXPECT_MATRIX_NEAR(identity.toRotationMatrix(), Eigen::Matrix3d::Identity());

  // [1, 1, 0, 0] / sqrt(2): 90 degrees about x.
  const Eigen::Quaterniond qx = RotationFromWxyz(1, 1, 0, 0);
  EXPECT_NEAR(qx.w(), std::sqrt(0.5), kTol);
  EXPECT_NEAR(qx.x(), std::sqrt(0.5), kTol);
  EXPECT_MATRIX_NEAR(qx.toRotationMatrix(), Matrix(1, 0, 0, 0, 0, -1, 0, 1, 0));

  // [0, 0, 3, 0]: 180 degrees about y.
  EXPECT_MATRIX_NEAR(RotationFromWxyz(0, 0, 3, 0).toRotationMatrix(),
                     Matrix(-1, 0, 0, 0, 1, 0, 0, 0, -1));
  // Order is w first: [0, 0, 0, 1] is 180 degrees about z, not the identity.
  EXPECT_MATRIX_NEAR(RotationFromWxyz(0, 0, 0, 1).toRotationMatrix(),
                     Matrix(-1, 0, 0, 0, -1, 0, 0, 0, 1));
}

TEST(PoseTest, PoseMapsPointsRotationFirst) {
  Pose X;
  X.position = Eigen::Vector3d(1, 2, 3);
  X.rotation = RotationFromRpyDeg(0, 0, 90);
  // Rz(90) (1, 0, 0) = (0, 1, 0), then + (1, 2, 3).
  EXPECT_VECTOR_NEAR(X * Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 3, 3));
  const Eigen::Isometry3d iso = X.ToIsometry();
  const Eigen::Vector3d p(4, -5, 6);
  EXPECT_VECTOR_NEAR(Eigen::Vector3d(iso * p), X * p);
  EXPECT_MATRIX_NEAR(Eigen::Matrix3d(iso.linear()), Matrix(0, -1, 0, 1, 0, 0, 0, 0, 1));
}

TEST(PoseTest, CompositionAppliesTheRightOperandFirst) {
  Pose X_AB;
  X_AB.position = Eigen::Vector3d(1, 2, 3);
  X_AB.rotation = RotationFromRpyDeg(0, 0, 90);
  Pose X_BC;
  X_BC.position = Eigen::Vector3d(1, 0, 0);
  X_BC.rotation = RotationFromRpyDeg(90, 0, 0);
  const Pose X_AC = X_AB * X_BC;
  // p_C = (0, 1, 0): X_BC gives Rx90 (0,1,0) + (1,0,0) = (1, 0, 1);
  // X_AB gives Rz90 (1,0,1) + (1,2,3) = (0,1,1) + (1,2,3) = (1, 3, 4).
  EXPECT_VECTOR_NEAR(X_AC * Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 3, 4));
  // Rz90 Rx90 multiplied out by hand.
  EXPECT_MATRIX_NEAR(X_AC.rotation.toRotationMatrix(), Matrix(0, 0, 1, 1, 0, 0, 0, 1, 0));
  EXPECT_VECTOR_NEAR(X_AC.position, Eigen::Vector3d(1, 3, 3));
  EXPECT_NEAR(X_AC.rotation.norm(), 1.0, kTol);
}

TEST(PoseTest, InverseUndoesThePose) {
  Pose X;
  X.position = Eigen::Vector3d(1, 2, 3);
  X.rotation = RotationFromRpyDeg(0, 0, 90);
  const Pose inv = X.Inverse();
  // Rz(-90) (1, 2, 3) = (2, -1, 3), negated.
  EXPECT_VECTOR_NEAR(inv.position, Eigen::Vector3d(-2, 1, -3));
  EXPECT_MATRIX_NEAR(inv.rotation.toRotationMatrix(), Matrix(0, 1, 0, -1, 0, 0, 0, 0, 1));

  Pose Y;
  Y.position = Eigen::Vector3d(-0.5, 7, 2);
  Y.rotation = RotationFromAxisAngle(Eigen::Vector3d(1, -2, 0.5), 1.1);
  for (const Pose& pose : {X, Y}) {
    const Pose id1 = pose * pose.Inverse();
    const Pose id2 = pose.Inverse() * pose;
    for (const Pose& id : {id1, id2}) {
      EXPECT_VECTOR_NEAR(id.position, Eigen::Vector3d::Zero().eval());
      EXPECT_MATRIX_NEAR(id.rotation.toRotationMatrix(), Eigen::Matrix3d::Identity());
    }
    const Eigen::Vector3d p(0.3, -4, 9);
    EXPECT_VECTOR_NEAR(pose.Inverse() * (pose * p), p);
  }
}

TEST(PoseTest, IdentityIsTheDefault) {
  const Pose X = Pose::Identity();
  EXPECT_EQ(X.position, Eigen::Vector3d::Zero());
  EXPECT_MATRIX_NEAR(X.rotation.toRotationMatrix(), Eigen::Matrix3d::Identity());
  EXPECT_VECTOR_NEAR(X * Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3));
}

TEST(PoseTest, RpyOfKnownRotations) {
  EXPECT_VECTOR_NEAR(RpyDegFromRotation(RotationFromAxisAngle(kZ, kPi / 2)),
                     Eigen::Vector3d(0, 0, 90));
  EXPECT_VECTOR_NEAR(RpyDegFromRotation(RotationFromAxisAngle(kX, -kPi / 6)),
                     Eigen::Vector3d(-30, 0, 0));
  EXPECT_VECTOR_NEAR(RpyDegFromRotation(RotationFromAxisAngle(kY, kPi / 4)),
                     Eigen::Vector3d(0, 45, 0));
  EXPECT_VECTOR_NEAR(RpyDegFromRotation(Eigen::Quaterniond::Identity()),
                     Eigen::Vector3d::Zero().eval());
}

TEST(PoseTest, RpyRoundTrip) {
  // Away from gimbal lock the angles come back exactly (roll, yaw in (-180, 180],
  // pitch in (-90, 90)).
  for (double roll : {-179.0, -120.0, -45.0, 0.0, 10.0, 90.0, 135.0, 180.0})
    for (double pitch : {-89.0, -60.0, -10.0, 0.0, 30.0, 75.0, 89.5})
      for (double yaw : {-170.0, -90.0, 0.0, 45.0, 100.0, 179.0}) {
        const Eigen::Vector3d rpy = RpyDegFromRotation(RotationFromRpyDeg(roll, pitch, yaw));
        EXPECT_NEAR(rpy.y(), pitch, 1e-9) << roll << " " << pitch << " " << yaw;
        // 180 and -180 are the same roll.
        EXPECT_NEAR(std::remainder(rpy.x() - roll, 360.0), 0.0, 1e-9)
            << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(std::remainder(rpy.z() - yaw, 360.0), 0.0, 1e-9)
            << roll << " " << pitch << " " << yaw;
      }
}

TEST(PoseTest, RpyAtGimbalLockGivesTheSameRotation) {
  // At pitch +-90 only yaw - roll (pitch 90) or yaw + roll (pitch -90) is defined; the
  // whole of it goes into yaw. Pitch comes from asin(-R(2,0)), whose argument is only
  // within ~1e-16 of 1 there, so the pitch is good to ~1e-6 degrees, not to 1e-12.
  for (double pitch : {90.0, -90.0})
    for (double roll : {-60.0, 0.0, 25.0}) {
      const double yaw = 40.0;
      const Eigen::Quaterniond q = RotationFromRpyDeg(roll, pitch, yaw);
      const Eigen::Vector3d rpy = RpyDegFromRotation(q);
      EXPECT_NEAR(rpy.x(), 0.0, 1e-9);
      EXPECT_NEAR(rpy.y(), pitch, 1e-5);
      EXPECT_NEAR(rpy.z(), pitch > 0 ? yaw - roll : yaw + roll, 1e-9);
      const Eigen::Quaterniond back = RotationFromRpyDeg(rpy.x(), rpy.y(), rpy.z());
      EXPECT_TRUE(back.toRotationMatrix().isApprox(q.toRotationMatrix(), 1e-7))
          << "pitch " << pitch << " roll " << roll << " -> " << rpy.transpose();
    }
}

}  // namespace
}  // namespace nudge

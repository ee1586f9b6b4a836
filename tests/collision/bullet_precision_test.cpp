// Double-precision Bullet headers linked against the float libraries link silently and
// answer wrongly. This test fails in that state: through the lead's self check, and through
// an independent GJK query on two overlapping boxes.

#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "collision/bullet_self_check.h"

namespace nudge::collision {
namespace {

TEST(BulletPrecision, SelfCheckFindsNoProblem) {
  EXPECT_EQ(BulletBuildProblem(), "");
  EXPECT_EQ(BulletScalarBytes(), 8);
  EXPECT_EQ(sizeof(btScalar), sizeof(double));
}

// Signed distance of two boxes (half extents 0.5 and 0.25, margin 0) whose centres are dx
// apart along x, by btGjkPairDetector with the EPA penetration solver.
double GjkSignedDistance(double dx) {
  btBoxShape a(btVector3(0.5, 0.5, 0.5));
  btBoxShape b(btVector3(0.25, 0.25, 0.25));
  a.setMargin(0.0);
  b.setMargin(0.0);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector detector(&a, &b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA.setIdentity();
  input.m_transformB.setIdentity();
  input.m_transformB.setOrigin(btVector3(dx, 0.01, -0.02));
  btPointCollector output;
  detector.getClosestPoints(input, output, nullptr);
  EXPECT_TRUE(output.m_hasResult);
  return output.m_distance;
}

TEST(BulletPrecision, IndependentGjkQueryOnBoxes) {
  // Faces 0.75 apart centre to centre: gap 0.25 at dx = 1, overlap 0.125 at dx = 0.625.
  EXPECT_NEAR(GjkSignedDistance(1.0), 0.25, 1e-9);
  EXPECT_NEAR(GjkSignedDistance(0.625), -0.125, 1e-6);
  EXPECT_NEAR(GjkSignedDistance(0.7500001), 1e-7, 1e-12);
}

}  // namespace
}  // namespace nudge::collision

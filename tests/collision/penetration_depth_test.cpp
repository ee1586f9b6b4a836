// Analytic penetration depths for collision/penetration_depth.h: box/box at several angles,
// box/sphere, sphere/sphere and convex hulls (against an independent brute-force facet
// enumeration of the Minkowski difference), each under several world frames (seeded random
// rotations and translations applied to both shapes), to 1e-9 relative. The Bullet EPA
// traps the issue measured are reproduced (on btGjkEpaSolver2 itself) and shown corrected.

#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "collision/penetration_depth.h"

namespace nudge::collision {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Frame {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
};

/// The identity and five seeded random frames.
std::vector<Frame> Frames() {
  std::vector<Frame> frames(1);
  std::mt19937_64 rng(20240505);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-50.0, 50.0);
  for (int i = 0; i < 5; ++i) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    frames.push_back({q.toRotationMatrix(), Vector3d(uniform(rng), uniform(rng), uniform(rng))});
  }
  return frames;
}

std::vector<Vector3d> BoxCorners(const Vector3d& centre, const Vector3d& half,
                                 const Matrix3d& R = Matrix3d::Identity()) {
  std::vector<Vector3d> out;
  for (int i = 0; i < 8; ++i)
    out.push_back(centre + R * Vector3d(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                                        i & 4 ? half.z() : -half.z()));
  return out;
}

ConvexPolytope InFrame(const std::vector<Vector3d>& points, const Frame& f, double radius = 0.0) {
  std::vector<Vector3d> moved;
  for (const Vector3d& p : points) moved.push_back(f.R * p + f.p);
  return MakeConvexPolytope(moved, radius);
}

void ExpectDepth(const PairDepth& d, double truth, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(d.penetrating);
  EXPECT_TRUE(d.certified);
  EXPECT_NEAR(d.lower, truth, 1e-9 * truth);
  EXPECT_NEAR(d.upper, truth, 1e-9 * truth);
}

Matrix3d Rz(double deg) {
  return Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Vector3d::UnitZ()).toRotationMatrix();
}

TEST(PenetrationDepth, AxisAlignedBoxesOverlappingAlongAnAxisGiveTheOverlap) {
  for (const Frame& f : Frames()) {
    const ConvexPolytope a = InFrame(BoxCorners(Vector3d::Zero(), Vector3d::Ones()), f);
    const ConvexPolytope b = InFrame(BoxCorners(Vector3d(1.5, 0, 0), Vector3d::Ones()), f);
    const PairDepth d = PenetrationDepth(a, b);
    ExpectDepth(d, 0.5, "faces flush: the trap");
    EXPECT_NEAR((d.direction - f.R * Vector3d::UnitX()).norm(), 0.0, 1e-9);
    const ConvexPolytope c = InFrame(BoxCorners(Vector3d(1.5, 0.3, -0.2), Vector3d(1, 0.7, 2)), f);
    // overlaps: x 0.5, y 1 + 0.7 - 0.3 = 1.4, z 1 + 2 - 0.2 = 2.8
    ExpectDepth(PenetrationDepth(a, c), 0.5, "offset box");
  }
}

TEST(PenetrationDepth, BoxEdgeIntoFaceAtSeveralAngles) {
  // A = [-1, 1]^3. B, a cube of half-size 1 turned by theta about z, its leftmost edge
  // pushed delta = 0.3 into A's +x face: centre c = (1 + cos + sin - delta, 0.2, 0.1).
  // The candidates (both signs of every face normal and edge cross product; the cross
  // products of B's z edges with A's x and y edges are A's face normals again):
  //   +x (A's face):            delta
  //   n1 = (cos, sin, 0) (B's face):  h_A(n1) + h_B(-n1) = (cos + sin) + 1 - c.n1
  //   n2 = (sin, -cos, 0) (B's face): (sin + cos) + 1 - c.n2
  //   every other axis (y, z, the opposite signs) needs more than 1.
  // At 10 deg n1 wins (0.2935: B's face is nearly parallel to A's and c_y pushes it in).
  const double delta = 0.3;
  for (const double theta : {0.0, 10.0, 30.0, 45.0, 60.0}) {
    const double t = theta * std::numbers::pi / 180.0, co = std::cos(t), si = std::sin(t);
    const Vector3d centre(1.0 + co + si - delta, 0.2, 0.1);
    const Vector3d n1(co, si, 0.0), n2(si, -co, 0.0);
    const double truth = std::min({delta, co + si + 1.0 - centre.dot(n1), si + co + 1.0 - centre.dot(n2)});
    EXPECT_LE(truth, delta);
    for (const Frame& f : Frames()) {
      const ConvexPolytope a = InFrame(BoxCorners(Vector3d::Zero(), Vector3d::Ones()), f);
      const ConvexPolytope b = InFrame(BoxCorners(centre, Vector3d::Ones(), Rz(theta)), f);
      ExpectDepth(PenetrationDepth(a, b), truth, "edge into face");
    }
  }
}

TEST(PenetrationDepth, BoxAndSphere) {
  const std::vector<Vector3d> box = BoxCorners(Vector3d::Zero(), Vector3d::Ones());
  for (const Frame& f : Frames()) {
    const ConvexPolytope a = InFrame(box, f);
    // Centre inside, 0.2 from the +x face: r + 0.2.
    ExpectDepth(PenetrationDepth(a, InFrame({Vector3d(0.8, 0.1, 0.0)}, f, 0.5)), 0.7, "centre inside");
    // Centre 0.2 outside the +x face: r - 0.2.
    ExpectDepth(PenetrationDepth(a, InFrame({Vector3d(1.2, 0.1, 0.0)}, f, 0.5)), 0.3, "centre outside");
    // Centre beyond a corner, at distance 0.2 sqrt 3: r - that.
    ExpectDepth(PenetrationDepth(a, InFrame({Vector3d(1.2, 1.2, 1.2)}, f, 0.5)), 0.5 - 0.2 * std::sqrt(3.0),
                "beyond a corner");
    // Beyond an edge: distance 0.2 sqrt 2.
    ExpectDepth(PenetrationDepth(a, InFrame({Vector3d(1.2, 1.2, 0.3)}, f, 0.5)), 0.5 - 0.2 * std::sqrt(2.0),
                "beyond an edge");
    EXPECT_FALSE(PenetrationDepth(a, InFrame({Vector3d(1.6, 0.0, 0.0)}, f, 0.5)).penetrating);
  }
}

TEST(PenetrationDepth, SphereAndSphere) {
  for (const Frame& f : Frames()) {
    const ConvexPolytope a = InFrame({Vector3d(0.0, 0.0, 0.0)}, f, 1.0);
    ExpectDepth(PenetrationDepth(a, InFrame({Vector3d(1.5, 0.0, 0.0)}, f, 0.8)), 0.3, "apart centres");
    ExpectDepth(PenetrationDepth(a, InFrame({Vector3d(0.3, -0.4, 0.0)}, f, 0.8)), 1.3, "close centres");
    EXPECT_FALSE(PenetrationDepth(a, InFrame({Vector3d(1.9, 0.0, 0.0)}, f, 0.8)).penetrating);
  }
}

/// Independent oracle: the distance from the origin to the boundary of conv{a - b}, by
/// enumerating every plane through three difference points that has all of them on one
/// side (brute force, no hull code shared with the implementation).
double BruteForceDepth(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b) {
  std::vector<Vector3d> d;
  for (const Vector3d& p : a)
    for (const Vector3d& q : b) d.push_back(p - q);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i + 1; j < d.size(); ++j)
      for (std::size_t k = j + 1; k < d.size(); ++k) {
        Vector3d n = (d[j] - d[i]).cross(d[k] - d[i]);
        if (n.norm() < 1e-12) continue;
        n.normalize();
        const double c = n.dot(d[i]);
        bool below = true, above = true;
        for (const Vector3d& x : d) {
          below = below && n.dot(x) <= c + 1e-12;
          above = above && n.dot(x) >= c - 1e-12;
        }
        if (below) best = std::min(best, c);
        if (above) best = std::min(best, -c);
      }
  return best;
}

TEST(PenetrationDepth, ConvexHullsAgreeWithBruteForceFacets) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int penetrating = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int na = 4 + trial % 4, nb = 4 + (trial / 4) % 3;  // tetrahedra and small hulls
    std::vector<Vector3d> a, b;
    for (int i = 0; i < na; ++i) a.emplace_back(u(rng), u(rng), u(rng));
    const Vector3d shift(0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng));
    for (int i = 0; i < nb; ++i) b.push_back(Vector3d(u(rng), u(rng), u(rng)) + shift);
    const double truth = BruteForceDepth(a, b);
    for (const Frame& f : Frames()) {
      const PairDepth d = PenetrationDepth(InFrame(a, f), InFrame(b, f));
      if (truth <= 1e-9) {
        EXPECT_FALSE(d.penetrating && d.upper > 1e-9) << "trial " << trial;
        continue;
      }
      ++penetrating;
      ExpectDepth(d, truth, "random hulls");
      // The direction realises the depth.
      const ConvexPolytope ha = InFrame(a, f), hb = InFrame(b, f);
      EXPECT_NEAR(ha.Support(d.direction) + hb.Support(-d.direction), truth, 1e-9 * truth);
    }
  }
  EXPECT_GT(penetrating, 60);  // most trials overlap
}

btConvexHullShape* HullShape(const std::vector<Vector3d>& points) {
  auto* shape = new btConvexHullShape;
  for (const Vector3d& p : points) shape->addPoint(btVector3(p.x(), p.y(), p.z()), false);
  shape->recalcLocalAabb();
  shape->setMargin(0.0);  // the default is 0.04
  return shape;
}

/// btGjkEpaSolver2::Penetration's depth, with the guess our EPA run uses (A's centroid
/// minus B's) or another one.
double BulletDepth(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b, const Vector3d* guess = nullptr) {
  std::unique_ptr<btConvexHullShape> sa(HullShape(a)), sb(HullShape(b));
  Vector3d g = Vector3d::Zero();
  for (const Vector3d& p : a) g += p / static_cast<double>(a.size());
  for (const Vector3d& p : b) g -= p / static_cast<double>(b.size());
  if (guess) g = *guess;
  btGjkEpaSolver2::sResults r;
  EXPECT_TRUE(btGjkEpaSolver2::Penetration(sa.get(), btTransform::getIdentity(), sb.get(), btTransform::getIdentity(),
                                           btVector3(g.x(), g.y(), g.z()), r));
  return -r.distance;
}

TEST(PenetrationDepth, BulletTrapsAreReproducedAndCorrected) {
  // Two axis-aligned boxes flush on four faces, overlapping by 0.5 along x.
  const std::vector<Vector3d> a = BoxCorners(Vector3d::Zero(), Vector3d::Ones());
  const std::vector<Vector3d> b = BoxCorners(Vector3d(1.5, 0, 0), Vector3d::Ones());
  const double bullet_depth = BulletDepth(a, b);
  EXPECT_NEAR(bullet_depth, 0.5 / std::sqrt(3.0), 1e-9) << "the -42% trap (0.577 times the depth)";

  const PairDepth d = PenetrationDepth(MakeConvexPolytope(a), MakeConvexPolytope(b));
  // Our EPA run is the same algorithm: the same wrong number, now with its status visible.
  EXPECT_NEAR(d.epa.raw_depth, bullet_depth, 1e-12);
  EXPECT_EQ(d.epa.status, EpaRecord::Status::kInvalidHull) << ToString(d.epa.status);
  EXPECT_FALSE(d.epa.raw_consistent) << "the support along EPA's normal disagrees with its depth";
  EXPECT_GT(d.epa.tries, 1);
  // A retry (1e-7 rad jitter or a 1e-4 margin) recovers the depth to EPA's accuracy (its
  // normal is off by the jitter); the certified value is exact.
  EXPECT_TRUE(d.epa.agrees) << d.epa.validated;
  EXPECT_NEAR(d.epa.validated, 0.5, kBulletEpaAccuracy);
  EXPECT_GE(d.epa.validated, 0.5 - 1e-12) << "a validated depth is an upper bound";
  ExpectDepth(d, 0.5, "certified");

  // A box edge pushed 0.3 into a face at 45 degrees.
  const Vector3d centre(1.0 + std::sqrt(2.0) - 0.3, 0.0, 0.0);
  const std::vector<Vector3d> c = BoxCorners(centre, Vector3d::Ones(), Rz(45));
  const Vector3d x_guess = Vector3d::UnitX();
  const double bullet_x = BulletDepth(a, c, &x_guess);
  std::printf("[ traps ] edge into face at 45 deg, true depth 0.3: btGjkEpaSolver2 %.6f with guess +x, "
              "%.6f with the centroid guess\n", bullet_x, BulletDepth(a, c));
  EXPECT_LT(bullet_x, 0.9 * 0.3) << "Bullet underestimates the edge-into-face depth";
  const PairDepth e = PenetrationDepth(MakeConvexPolytope(a), MakeConvexPolytope(c));
  EXPECT_NEAR(e.epa.raw_depth, BulletDepth(a, c), 1e-12) << "same algorithm, same guess, same answer";
  ExpectDepth(e, 0.3, "edge into face, certified");
}

TEST(PenetrationDepth, EpaCountsOnABoxGridAreCorrected) {
  // CAD-like: unit boxes on a grid, overlapping a probe box by fractions of the grid step.
  const ConvexPolytope probe = MakeConvexPolytope(BoxCorners(Vector3d::Zero(), Vector3d(1, 1, 1)));
  int runs = 0, raw_wrong = 0, still_wrong = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -2; k <= 2; ++k) {
        const Vector3d c(0.45 * i, 0.45 * j, 0.5 * k);
        const PairDepth d = PenetrationDepth(probe, MakeConvexPolytope(BoxCorners(c, Vector3d(0.5, 0.5, 0.5))));
        if (!d.penetrating) continue;
        // Axis-aligned boxes: the depth is the least overlap over the three axes.
        double truth = 1e300;
        for (int a = 0; a < 3; ++a) truth = std::min(truth, 1.5 - std::abs(c[a]));
        EXPECT_NEAR(d.lower, truth, 1e-9 * truth);
        EXPECT_NEAR(d.upper, truth, 1e-9 * truth);
        ++runs;
        raw_wrong += std::abs(d.epa.raw_depth - truth) > kBulletEpaAccuracy;
        still_wrong += !d.epa.agrees;
      }
  std::printf("[ grid ] %d penetrating pairs, Bullet EPA raw depth wrong in %d, after validated retries %d\n",
              runs, raw_wrong, still_wrong);
  EXPECT_GT(runs, 200);
  EXPECT_GT(raw_wrong, 0) << "the trap should show on flush boxes";
}

TEST(PenetrationDepth, OverlapIntervalAlongADirection) {
  const ConvexPolytope a = MakeConvexPolytope(BoxCorners(Vector3d::Zero(), Vector3d::Ones()));
  const ConvexPolytope b = MakeConvexPolytope(BoxCorners(Vector3d::Zero(), Vector3d::Constant(0.5)));
  OverlapInterval i = OverlapAlong(a, b, Vector3d::UnitX());
  ASSERT_FALSE(i.empty);
  EXPECT_NEAR(i.lo, -1.5, 1e-12);
  EXPECT_NEAR(i.hi, 1.5, 1e-12);
  i = OverlapAlong(a, b, Vector3d(1, 1, 0).normalized());
  ASSERT_FALSE(i.empty);
  EXPECT_NEAR(i.hi, 1.5 * std::sqrt(2.0), 1e-12);
  // Moving along y a box beside A in x never overlaps it.
  const ConvexPolytope c = MakeConvexPolytope(BoxCorners(Vector3d(2.0, 0, 0), Vector3d::Constant(0.5)));
  EXPECT_TRUE(OverlapAlong(a, c, Vector3d::UnitY()).empty);
}

TEST(PenetrationDepth, HullOfPointsKeepsOnlyHullVerticesAndOutwardNormals) {
  std::vector<Vector3d> points = BoxCorners(Vector3d::Zero(), Vector3d::Ones());
  points.emplace_back(0.1, 0.2, 0.3);  // interior
  const ConvexPolytope c = MakeConvexPolytope(points);
  EXPECT_EQ(c.vertices.size(), 8u);
  EXPECT_EQ(c.face_normals.size(), 6u);
  EXPECT_EQ(c.edge_directions.size(), 3u);
  for (const Vector3d& n : c.face_normals) EXPECT_NEAR(c.Support(n), 1.0, 1e-12);
}

}  // namespace
}  // namespace nudge::collision

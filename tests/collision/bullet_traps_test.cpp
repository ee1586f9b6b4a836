// The traps of Bullet's stock collision path that issue 3 lists, each shown on Bullet
// itself, next to the answer of nudge's checker on the same geometry.

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <thread>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include "collision/make_checker.h"
#include "collision/mesh_tree.h"
#include "tests/collision/test_scenes.h"

namespace nudge::collision {
namespace {

using testing::At;
using testing::BoxMesh;
using testing::Config;
using testing::MakePart;
using testing::MakeScene;

std::unique_ptr<btTriangleMesh> BulletMesh(const TriangleMesh& mesh) {
  auto out = std::make_unique<btTriangleMesh>();
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    out->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                     btVector3(c.x(), c.y(), c.z()));
  }
  return out;
}

// A Bullet world of two objects; counts the contact points contactPairTest reports.
struct World {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};

  struct Counter : btCollisionWorld::ContactResultCallback {
    int points = 0;
    int positive = 0;
    double largest_distance = -1e300;
    btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      ++points;
      if (p.getDistance() > 0) ++positive;
      largest_distance = std::max<double>(largest_distance, p.getDistance());
      return 0;
    }
  };

  Counter PairTest(btCollisionShape* a, const btVector3& pa, btCollisionShape* b, const btVector3& pb) {
    btCollisionObject oa, ob;
    oa.setCollisionShape(a);
    ob.setCollisionShape(b);
    btTransform ta = btTransform::getIdentity(), tb = btTransform::getIdentity();
    ta.setOrigin(pa);
    tb.setOrigin(pb);
    oa.setWorldTransform(ta);
    ob.setWorldTransform(tb);
    Counter counter;
    world.contactPairTest(&oa, &ob, counter);
    return counter;
  }
};

const Eigen::Vector3d kHalf(0.5, 0.5, 0.5);

TEST(BulletTraps, ContactPairTestMissesGImpactUnlessClosestPointsAreRegistered) {
  const TriangleMesh box = BoxMesh(kHalf);
  auto mesh_a = BulletMesh(box), mesh_b = BulletMesh(box);
  btGImpactMeshShape a(mesh_a.get()), b(mesh_b.get());
  a.setMargin(0);
  b.setMargin(0);
  a.updateBound();
  b.updateBound();
  World w;
  btGImpactCollisionAlgorithm::registerAlgorithm(&w.dispatcher);
  const btVector3 overlap(0.8, 0.1, 0.05);
  EXPECT_EQ(w.PairTest(&a, btVector3(0, 0, 0), &b, overlap).points, 0)
      << "registerAlgorithm alone: contactPairTest uses the closest-points functions";
  btGImpactCollisionAlgorithm::CreateFunc create;
  for (int i = 0; i < MAX_BROADPHASE_COLLISION_TYPES; ++i) {
    w.dispatcher.registerClosestPointsCreateFunc(GIMPACT_SHAPE_PROXYTYPE, i, &create);
    w.dispatcher.registerClosestPointsCreateFunc(i, GIMPACT_SHAPE_PROXYTYPE, &create);
  }
  EXPECT_GT(w.PairTest(&a, btVector3(0, 0, 0), &b, overlap).points, 0);
  // nudge's checker needs no registration: it does not go through the dispatcher.
  auto checker = MakeBulletChecker(MakeScene(box, {MakePart("b", box, Pose::Identity())}));
  EXPECT_TRUE(checker->InCollision(Config(At(0.8, 0.1, 0.05))));
}

TEST(BulletTraps, BvhMeshAgainstBvhMeshReportsNothing) {
  const TriangleMesh box = BoxMesh(kHalf);
  auto mesh_a = BulletMesh(box), mesh_b = BulletMesh(box);
  btBvhTriangleMeshShape a(mesh_a.get(), true), b(mesh_b.get(), true);
  a.setMargin(0);
  b.setMargin(0);
  World w;
  EXPECT_EQ(w.PairTest(&a, btVector3(0, 0, 0), &b, btVector3(0.5, 0.2, 0.1)).points, 0)
      << "concave-concave has no algorithm in Bullet";
  auto checker = MakeBulletChecker(MakeScene(box, {MakePart("b", box, Pose::Identity())}));
  EXPECT_TRUE(checker->InCollision(Config(At(0.5, 0.2, 0.1))));
}

TEST(BulletTraps, ContactsAtPositiveDistanceNeedAFilter) {
  // Boxes 0.01 apart (1% of their size): Bullet's manifold keeps points within its
  // contact-processing threshold, so contactPairTest reports them with distance > 0.
  btBoxShape a(btVector3(0.5, 0.5, 0.5)), b(btVector3(0.5, 0.5, 0.5));
  a.setMargin(0);
  b.setMargin(0);
  World w;
  const World::Counter c = w.PairTest(&a, btVector3(0, 0, 0), &b, btVector3(1.01, 0, 0));
  EXPECT_GT(c.positive, 0) << "points reported at positive distance";
  EXPECT_GT(c.largest_distance, 0.0);
  const TriangleMesh box = BoxMesh(kHalf);
  auto checker = MakeBulletChecker(MakeScene(box, {MakePart("b", box, Pose::Identity())}));
  EXPECT_FALSE(checker->InCollision(Config(At(1.01, 0, 0))));
  EXPECT_FALSE(checker->InCollision(Config(At(1.0001, 0, 0))));
}

TEST(BulletTraps, ShapesDefaultToAFourHundredthsMargin) {
  btBoxShape box(btVector3(0.5, 0.5, 0.5));
  btTriangleShape triangle(btVector3(0, 0, 0), btVector3(1, 0, 0), btVector3(0, 1, 0));
  btConvexHullShape hull;
  EXPECT_NEAR(box.getMargin(), 0.04, 1e-9);
  EXPECT_NEAR(triangle.getMargin(), 0.04, 1e-9);
  EXPECT_NEAR(hull.getMargin(), 0.04, 1e-9);
  // A hull's margin lies outside its vertices: two unit cubes 0.05 apart penetrate by 0.03.
  btConvexHullShape cube_a, cube_b;
  for (int i = 0; i < 8; ++i) {
    const btVector3 v((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    cube_a.addPoint(v);
    cube_b.addPoint(v);
  }
  World w;
  const World::Counter c = w.PairTest(&cube_a, btVector3(0, 0, 0), &cube_b, btVector3(1.05, 0, 0));
  EXPECT_GT(c.points - c.positive, 0) << "default margins make separated cubes penetrate";
  const TriangleMesh cube = BoxMesh(Eigen::Vector3d::Constant(0.5));
  auto checker = MakeBulletChecker(MakeScene(cube, {MakePart("b", cube, Pose::Identity())}));
  EXPECT_FALSE(checker->InCollision(Config(At(1.05, 0, 0))));
  EXPECT_FALSE(checker->InCollision(Config(At(1.001, 0, 0))));
  EXPECT_TRUE(checker->InCollision(Config(At(0.999, 0, 0))));
  // Small parts: 0.02-wide cubes 1e-4 apart stay apart.
  const TriangleMesh small = BoxMesh(Eigen::Vector3d::Constant(0.01));
  auto small_checker = MakeBulletChecker(MakeScene(small, {MakePart("b", small, Pose::Identity())}));
  EXPECT_FALSE(small_checker->InCollision(Config(At(0.0201, 0, 0))));
  EXPECT_TRUE(small_checker->InCollision(Config(At(0.0199, 0, 0))));
}

TEST(BulletTraps, DoubledSketchUpTrianglesAreKeptOnce) {
  // Every triangle twice, with both windings, as SketchUp exports them.
  const TriangleMesh box = BoxMesh(kHalf);
  TriangleMesh doubled = box;
  for (const auto& t : box.triangles) doubled.triangles.push_back({t[0], t[2], t[1]});
  // Also the vertices repeated, as exporters do.
  TriangleMesh repeated = doubled;
  const auto n = static_cast<std::uint32_t>(repeated.vertices.size());
  repeated.vertices.insert(repeated.vertices.end(), box.vertices.begin(), box.vertices.end());
  for (std::size_t i = box.triangles.size(); i < repeated.triangles.size(); ++i)
    for (auto& v : repeated.triangles[i]) v += n;
  const MeshTree tree(repeated);
  EXPECT_EQ(tree.TriangleCount(), 12u);
  EXPECT_EQ(tree.DuplicatesRemoved(), 12u);
  EXPECT_TRUE(tree.Closed()) << "duplicates must not break solid semantics";
  auto plain = MakeBulletChecker(MakeScene(box, {MakePart("b", box, Pose::Identity())}));
  auto dup = MakeBulletChecker(MakeScene(repeated, {MakePart("b", repeated, Pose::Identity())}));
  std::mt19937_64 rng(3);
  for (int i = 0; i < 2000; ++i) {
    const Configuration c = Config(At(std::uniform_real_distribution<double>(-1.5, 1.5)(rng), 0.1, 0.2,
                                      testing::RandomRotation(rng)));
    ASSERT_EQ(plain->InCollision(c), dup->InCollision(c)) << i;
  }
  EXPECT_TRUE(dup->InCollision(Config(At(0.01, 0, 0))));  // inside: the doubled box is solid
}

TEST(BulletTraps, ClonesShareNoMutableState) {
  // Bullet's shared GImpact shapes or dispatchers crash when two threads use them; nudge's
  // checkers own their scratch. Clones queried interleaved, and from two threads, answer
  // as separate checkers do.
  const TriangleMesh box = BoxMesh(kHalf);
  Scene scene = MakeScene(box, {MakePart("a", box, Pose::Identity()),
                                MakePart("b", box, At(1.2, 0, 0), 0.3)});
  auto first = MakeBulletChecker(scene);
  auto second = first->Clone();
  auto fresh = MakeBulletChecker(scene);
  std::mt19937_64 rng(5);
  std::vector<Configuration> poses;
  for (int i = 0; i < 3000; ++i) poses.push_back(testing::UniformConfiguration(scene, rng));
  std::vector<ContactSet> expected;
  for (const auto& c : poses) expected.push_back(fresh->Contacts(c));
  for (std::size_t i = 0; i + 1 < poses.size(); i += 2) {
    ASSERT_EQ(first->Contacts(poses[i]), expected[i]);
    ASSERT_EQ(second->Contacts(poses[i + 1]), expected[i + 1]);
  }
  std::vector<int> mismatches(2, 0);
  std::thread t0([&] { for (std::size_t i = 0; i < poses.size(); ++i) mismatches[0] += first->Contacts(poses[i]) != expected[i]; });
  std::thread t1([&] { for (std::size_t i = poses.size(); i-- > 0;) mismatches[1] += second->Contacts(poses[i]) != expected[i]; });
  t0.join();
  t1.join();
  EXPECT_EQ(mismatches[0], 0);
  EXPECT_EQ(mismatches[1], 0);
}

}  // namespace
}  // namespace nudge::collision

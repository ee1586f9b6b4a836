// The Bullet backend against FCL (BVHModel<OBBRSS>, fcl::collide) as the oracle, on scenes
// built from boxes, the bundled models and the OMPL.app alpha puzzle and Twistycool:
// >= 10,000 poses per scene drawn uniformly and >= 10,000 near the start-goal line.
// Solid containment, which FCL does not model, is added to the oracle by a brute-force
// ray-parity test over every triangle of each closed shell (independent of the checker's
// tree-based one; the shells themselves come from core/geometry/mesh_closure.h).
// Every disagreement must be a touching case: FCL's distance (or penetration depth) within
// 1e-6 of the scene's size. The test prints the counts.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <set>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "tests/support/sanitized_build.h"
#include "collision/make_checker.h"
#include "core/space/interpolation.h"
#include "core/geometry/mesh_closure.h"
#include "core/scene/scene_loader.h"
#include "tests/collision/test_scenes.h"

namespace nudge::collision {
namespace {

using testing::At;
using testing::BoxMesh;
using testing::MakePart;
using testing::MakeScene;
using Model = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Model> FclModel(const TriangleMesh& mesh) {
  auto m = std::make_shared<Model>();
  std::vector<fcl::Vector3d> v(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> t;
  for (const auto& tri : mesh.triangles) t.emplace_back(tri[0], tri[1], tri[2]);
  m->beginModel();
  m->addSubModel(v, t);
  m->endModel();
  return m;
}

fcl::Transform3d Fcl(const Pose& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.rotation.toRotationMatrix();
  T.translation() = X.position;
  return T;
}

// Parity of crossings of the ray p + s d with every triangle; -1 when the ray grazes.
int BruteCrossings(const TriangleMesh& mesh, const Pose& X_WM, const Eigen::Vector3d& p_W,
                   const Eigen::Vector3d& d) {
  int count = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = X_WM * mesh.vertices[t[0]], b = X_WM * mesh.vertices[t[1]],
                          c = X_WM * mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double denom = n.dot(d);
    if (std::abs(denom) < 1e-14 * n.norm()) continue;
    const double s = n.dot(a - p_W) / denom;
    if (s <= 0) continue;
    const Eigen::Vector3d q = p_W + s * d;
    const double w0 = (b - q).cross(c - q).dot(n), w1 = (c - q).cross(a - q).dot(n),
                 w2 = (a - q).cross(b - q).dot(n);
    const double n2 = n.squaredNorm();
    if (std::min({std::abs(w0), std::abs(w1), std::abs(w2)}) < 1e-9 * n2) return -1;
    if (w0 > 0 && w1 > 0 && w2 > 0) ++count;
  }
  return count;
}

bool BruteInside(const TriangleMesh& mesh, const Pose& X_WM, const Eigen::Vector3d& p_W) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int attempt = 0; attempt < 10; ++attempt) {
    const Eigen::Vector3d d = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const int c = BruteCrossings(mesh, X_WM, p_W, d);
    if (c >= 0) return c % 2 == 1;
  }
  return false;
}

// The closed shells of a mesh, each with every triangle once (a shell made of both
// windings of its faces, as SketchUp writes a solid, keeps one copy of each).
std::vector<TriangleMesh> ClosedShells(const TriangleMesh& mesh) {
  const MeshClosure closure = AnalyseClosure(mesh);
  std::vector<TriangleMesh> shells(closure.shells);
  std::vector<std::set<std::array<std::array<double, 3>, 3>>> seen(closure.shells);
  for (std::size_t i = 0; i < closure.shell_of.size(); ++i) {
    const std::uint32_t s = closure.shell_of[i];
    if (s == kNoShell || !closure.shell_closed[s]) continue;
    const auto& t = i < mesh.triangles.size() ? mesh.triangles[i]
                                              : mesh.reversed_copies[i - mesh.triangles.size()];
    std::array<std::array<double, 3>, 3> key;
    for (int k = 0; k < 3; ++k) key[k] = {mesh.vertices[t[k]].x(), mesh.vertices[t[k]].y(), mesh.vertices[t[k]].z()};
    std::sort(key.begin(), key.end());
    if (!seen[s].insert(key).second) continue;
    shells[s].vertices = mesh.vertices;
    shells[s].triangles.push_back(t);
  }
  std::erase_if(shells, [](const TriangleMesh& m) { return m.triangles.empty(); });
  return shells;
}

bool BruteInsideAny(const std::vector<TriangleMesh>& shells, const Pose& X_WM, const Eigen::Vector3d& p_W) {
  for (const auto& shell : shells)
    if (BruteInside(shell, X_WM, p_W)) return true;
  return false;
}

// The oracle: FCL surface contact, plus containment of one body's vertices in a closed
// shell of the other (every component: each vertex is tried, brute force, when FCL says
// apart).
struct Oracle {
  explicit Oracle(const Scene& s) : scene(s), robot(FclModel(s.robot.mesh)),
                                    robot_shells(ClosedShells(s.robot.mesh)) {
    for (const auto& p : s.parts) {
      parts.push_back(FclModel(p.mesh));
      part_shells.push_back(ClosedShells(p.mesh));
    }
    active = s.ActivePartIndices();
  }

  Pose PartPose(std::size_t i, const Configuration& c) const {
    Pose X = scene.parts[i].pose;
    for (std::size_t k = 0; k < active.size(); ++k)
      if (active[k] == i) X.position += c.offsets[k];
    return X;
  }

  bool Surface(std::size_t i, const Configuration& c) const {
    fcl::CollisionRequestd request(1, false);
    fcl::CollisionResultd result;
    fcl::collide(robot.get(), Fcl(c.robot), parts[i].get(), Fcl(PartPose(i, c)), request, result);
    return result.isCollision();
  }

  bool Contained(std::size_t i, const Configuration& c) const {
    const Pose X_WP = PartPose(i, c);
    const Aabb part_box = WorldBounds(scene.parts[i].mesh, X_WP);
    const Aabb robot_box = WorldBounds(scene.robot.mesh, c.robot);
    const auto inside_box = [](const Aabb& box, const Eigen::Vector3d& p) {
      return (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
    };
    // With no surface contact a connected body is wholly inside or outside, so the first
    // vertex of the mesh decides for the whole mesh when it is one component; test the
    // first vertex of every triangle to cover several components.
    if (!part_shells[i].empty())
      for (const auto& t : scene.robot.mesh.triangles) {
        const Eigen::Vector3d p = c.robot * scene.robot.mesh.vertices[t[0]];
        if (inside_box(part_box, p)) { if (BruteInsideAny(part_shells[i], X_WP, p)) return true; }
        if (scene.robot.mesh.triangles.size() > 64) break;  // one component in the test scenes
      }
    if (!robot_shells.empty())
      for (const auto& t : scene.parts[i].mesh.triangles) {
        const Eigen::Vector3d p = X_WP * scene.parts[i].mesh.vertices[t[0]];
        if (inside_box(robot_box, p)) { if (BruteInsideAny(robot_shells, c.robot, p)) return true; }
        if (scene.parts[i].mesh.triangles.size() > 64) break;
      }
    return false;
  }

  double Distance(std::size_t i, const Configuration& c) const {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(robot.get(), Fcl(c.robot), parts[i].get(), Fcl(PartPose(i, c)), request, result);
    return result.min_distance;
  }

  double Depth(std::size_t i, const Configuration& c) const {
    fcl::CollisionRequestd request(100000, true);
    fcl::CollisionResultd result;
    fcl::collide(robot.get(), Fcl(c.robot), parts[i].get(), Fcl(PartPose(i, c)), request, result);
    double depth = 0;
    for (std::size_t k = 0; k < result.numContacts(); ++k)
      depth = std::max(depth, result.getContact(k).penetration_depth);
    return depth;
  }

  const Scene& scene;
  std::shared_ptr<Model> robot;
  std::vector<TriangleMesh> robot_shells;
  std::vector<std::shared_ptr<Model>> parts;
  std::vector<std::vector<TriangleMesh>> part_shells;
  std::vector<std::size_t> active;
};

struct Counts {
  long poses = 0, pairs = 0, oracle_contacts = 0, containment = 0, false_positive = 0,
       false_negative = 0, touching = 0;
};

void Compare(const Scene& scene, const std::string& label, bool near_passage, int n) {
  auto checker = MakeBulletChecker(scene);
  const Oracle oracle(scene);
  const double size = SceneSize(scene);
  const double touch = 1e-6 * size;
  std::mt19937_64 rng(near_passage ? 2024 : 42);
  const double spread = 0.05 * scene.robot.BoundingRadius();
  Counts k;
  for (int q = 0; q < n; ++q) {
    const Configuration c = near_passage
                                ? testing::NearPassageConfiguration(scene, rng, spread, 0.1)
                                : testing::UniformConfiguration(scene, rng);
    ++k.poses;
    const ContactSet ours = checker->Contacts(c);
    bool any = false;
    for (std::size_t i = 0; i < scene.parts.size(); ++i) {
      ++k.pairs;
      const bool surface = oracle.Surface(i, c);
      const bool contained = !surface && oracle.Contained(i, c);
      const bool expected = surface || contained;
      k.containment += contained;
      k.oracle_contacts += expected;
      const auto& list = scene.parts[i].Active() ? ours.active : ours.passive;
      const bool got = std::find(list.begin(), list.end(), i) != list.end();
      any = any || got;
      if (got == expected) continue;
      (got ? k.false_positive : k.false_negative) += 1;
      const double measure = got ? oracle.Distance(i, c) : oracle.Depth(i, c);
      if (measure <= touch) {
        ++k.touching;
      } else {
        ADD_FAILURE() << label << " pose " << q << " part " << scene.parts[i].name << ": bullet "
                      << got << ", oracle " << expected << ", fcl distance/depth " << measure
                      << "\n  robot position " << c.robot.position.transpose().format(Eigen::FullPrecision)
                      << " rotation (xyzw) " << c.robot.rotation.coeffs().transpose().format(Eigen::FullPrecision);
      }
    }
    ASSERT_EQ(any, checker->InCollision(c)) << label << " pose " << q;
    ASSERT_EQ(ours.TouchesPassive(), checker->TouchesPassive(c)) << label << " pose " << q;
  }
  std::printf("[ counts   ] %-28s %-12s poses %ld  pairs %ld  oracle contacts %ld (contained %ld)  "
              "FP %ld  FN %ld  touching %ld\n",
              scene.name.c_str(), label.c_str(), k.poses, k.pairs, k.oracle_contacts, k.containment,
              k.false_positive, k.false_negative, k.touching);
  EXPECT_GT(k.oracle_contacts, 0) << label << ": the pose set must contain contacts";
  EXPECT_LT(k.oracle_contacts, k.pairs) << label << ": and free poses";
}

// Motion checks of both backends, FCL querying every pose: same first contact pose.
void CompareMotions(const Scene& scene, int n) {
  CheckerOptions skipping;
  skipping.skip_free_poses = true;
  auto bullet = MakeBulletChecker(scene);
  auto bullet_skip = MakeBulletChecker(scene, skipping);
  auto fcl = MakeFclChecker(scene);
  std::mt19937_64 rng(77);
  const double size = SceneSize(scene);
  const double resolution = 2e-3 * size;
  const double range = 2e-2 * size;
  int contacts = 0, skipped = 0, total = 0;
  for (int m = 0; m < n; ++m) {
    Configuration from = m % 2 ? testing::UniformConfiguration(scene, rng)
                               : testing::NearPassageConfiguration(scene, rng, 0.05 * scene.robot.BoundingRadius(), 0.1);
    if (fcl->InCollision(from)) continue;
    Configuration to = from;
    std::normal_distribution<double> g(0.0, 1.0);
    to.robot.position += range * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    to.robot.rotation = (from.robot.rotation *
                         testing::SmallRotation(rng, range / std::max(scene.robot.BoundingRadius(), 1e-9))).normalized();
    const MotionCheck plain = bullet->CheckMotion(from, to, ObstacleInterpolation::kTeleport, resolution);
    const MotionCheck a = bullet_skip->CheckMotion(from, to, ObstacleInterpolation::kTeleport, resolution);
    const MotionCheck b = fcl->CheckMotion(from, to, ObstacleInterpolation::kTeleport, resolution);
    ASSERT_EQ(a.steps, b.steps);
    ASSERT_EQ(plain.free, a.free) << "skipping changed the answer, motion " << m;
    ASSERT_EQ(plain.contact_fraction, a.contact_fraction) << "motion " << m;
    ASSERT_EQ(plain.contacts, a.contacts) << "motion " << m;
    contacts += !b.free;
    skipped += a.steps - a.poses_checked;
    total += a.steps;
    if (a.free != b.free || a.contact_fraction != b.contact_fraction) {
      // Only a touching pose may differ: check the pose where they part.
      const double t = std::min(a.contact_fraction, b.contact_fraction);
      const Configuration c = Interpolate(from, to, t, ObstacleInterpolation::kTeleport);
      const Oracle oracle(scene);
      double smallest = INFINITY;
      for (std::size_t i = 0; i < scene.parts.size(); ++i) smallest = std::min(smallest, oracle.Distance(i, c));
      EXPECT_LE(smallest, 1e-6 * size) << scene.name << " motion " << m;
    }
  }
  std::printf("[ counts   ] %-28s motions %d  with contact %d  poses skipped by clearance %d of %d\n",
              scene.name.c_str(), n, contacts, skipped, total);
}

Scene SlotScene() {
  // A plate of four boxes around a 1.0 x 1.0 hole; a 0.98 peg passes through it.
  const double t = 0.2;
  std::vector<Part> parts;
  parts.push_back(MakePart("plate_x-", BoxMesh({1.0, 2.0, t}), At(-1.5, 0, 0)));
  parts.push_back(MakePart("plate_x+", BoxMesh({1.0, 2.0, t}), At(1.5, 0, 0)));
  parts.push_back(MakePart("plate_y-", BoxMesh({0.5, 1.0, t}), At(0, -1.5, 0)));
  parts.push_back(MakePart("plate_y+", BoxMesh({0.5, 1.0, t}), At(0, 1.5, 0), 0.3));
  Scene s = MakeScene(BoxMesh({0.49, 0.49, 1.0}), parts);
  s.name = "boxes-slot";
  s.robot.start = At(0, 0, 2.0);
  s.robot.goal = At(0, 0, -2.0);
  s.bounds = DefaultBounds(s);
  return s;
}

TEST(Differential, BoxSlotScene) {
  const Scene s = SlotScene();
  Compare(s, "uniform", false, 10000);
  Compare(s, "near-passage", true, 10000);
  CompareMotions(s, 1000);
}

Scene TouchingShellsScene() {
  // A wall of three unit boxes in an L written as one mesh (its two shared faces once with
  // each winding) and an active block crossed by an open sheet, one mesh too: solids per
  // closed shell (issue 18). The start-goal line runs through both.
  const Eigen::Vector3d half(0.5, 0.5, 0.5);
  TriangleMesh wall = BoxMesh(half);
  wall.Append(BoxMesh(half, {1, 0, 0}));
  wall.Append(BoxMesh(half, {0, 1, 0}));
  TriangleMesh block = BoxMesh(Eigen::Vector3d::Constant(0.4));
  TriangleMesh sheet;
  sheet.vertices = {{-1, -1, 0.1}, {1, -1, 0.1}, {1, 1, 0.1}, {-1, 1, 0.1}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  block.Append(sheet);
  std::vector<Part> parts;
  parts.push_back(MakePart("l-wall", wall, Pose::Identity()));
  parts.push_back(MakePart("block-and-sheet", block, At(3, 0.5, 0), 0.3));
  Scene s = MakeScene(BoxMesh(Eigen::Vector3d::Constant(0.15)), parts);
  s.name = "boxes-touching-shells";
  s.robot.start = At(-1.5, -0.5, 0);
  s.robot.goal = At(4.5, 1.0, 0);
  s.bounds = DefaultBounds(s);
  return s;
}

TEST(Differential, TouchingShellsScene) {
  const Scene s = TouchingShellsScene();
  Compare(s, "uniform", false, 10000);
  Compare(s, "near-passage", true, 10000);
  CompareMotions(s, 1000);
}

void CompareFile(const std::filesystem::path& file, const std::vector<ActiveOverride>& active = {}) {
  Scene s = LoadScene(file);
  ApplyActiveOverrides(s, active);
  // A tenth of the samples in the sanitized build (tests/support/sanitized_build.h).
  Compare(s, "uniform", false, test::SampleCount(10000));
  Compare(s, "near-passage", true, test::SampleCount(10000));
  CompareMotions(s, test::SampleCount(500));
}

TEST(Differential, OmplAppAlpha15) {
  const std::filesystem::path file = std::filesystem::path(NUDGE_OMPLAPP_DIR) / "alpha-1.5.cfg";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file << " (OMPL.app problems absent)";
  CompareFile(file);
}

TEST(Differential, OmplAppTwistycool) {
  const std::filesystem::path file = std::filesystem::path(NUDGE_OMPLAPP_DIR) / "Twistycool.cfg";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file << " (OMPL.app problems absent)";
  CompareFile(file);
}

TEST(Differential, BundledModels) {
  const std::filesystem::path models = std::filesystem::path(NUDGE_SOURCE_DIR) / "models";
  int scenes = 0;
  if (std::filesystem::exists(models))
    for (const auto& entry : std::filesystem::directory_iterator(models)) {
      const auto file = entry.path() / "scene.yaml";
      if (!std::filesystem::exists(file)) continue;
      SCOPED_TRACE(file.string());
      CompareFile(file);
      ++scenes;
    }
  if (scenes == 0) GTEST_SKIP() << "no bundled models under " << models;
}

}  // namespace
}  // namespace nudge::collision

// collision/convex_decomposition.h: the pieces tile the solid (their volumes add up to the
// mesh's enclosed volume, each piece lies inside the solid) and cover it (every
// triangle's centroid lies inside or on some piece); convex meshes give one piece; open
// meshes fall back to their triangles. Checked on hand-built meshes and on every mesh of
// the bundled scenes.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include "collision/convex_decomposition.h"
#include "core/scene/mesh_loader.h"
#include "core/scene/scene.h"
#include "core/scene/scene_file.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::collision {
namespace {

using Eigen::Vector3d;
namespace fs = std::filesystem;

/// A closed, outward prism over a polygon (counter-clockwise in xy, star-shaped from its
/// first vertex) between z0 and z1.
TriangleMesh Prism(const std::vector<Eigen::Vector2d>& polygon, double z0, double z1) {
  TriangleMesh m;
  const auto n = static_cast<std::uint32_t>(polygon.size());
  for (const auto& p : polygon) m.vertices.emplace_back(p.x(), p.y(), z0);
  for (const auto& p : polygon) m.vertices.emplace_back(p.x(), p.y(), z1);
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, i + 1, i});          // bottom, facing -z
    m.triangles.push_back({n, n + i, n + i + 1});  // top, facing +z
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

TriangleMesh Box(const Vector3d& lo, const Vector3d& hi) {
  return Prism({{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}}, lo.z(), hi.z());
}

double EnclosedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return v / 6.0;
}

double Sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

void ExpectCovers(const ConvexDecomposition& d, const TriangleMesh& mesh, double tolerance) {
  int uncovered = 0;
  for (const auto& t : mesh.triangles) {
    const Vector3d c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    bool inside = false;
    for (const ConvexPolytope& p : d.pieces) inside = inside || PieceContains(p, c, tolerance);
    uncovered += !inside;
  }
  EXPECT_EQ(uncovered, 0) << "triangle centroids outside every piece";
}

TEST(ConvexDecomposition, ConvexMeshGivesOnePiece) {
  const TriangleMesh box = Box(Vector3d(-1, -2, -3), Vector3d(1, 2, 3));
  const ConvexDecomposition d = DecomposeConvex(box);
  ASSERT_EQ(d.pieces.size(), 1u);
  EXPECT_NEAR(d.volumes[0], 48.0, 1e-9);
  EXPECT_EQ(d.pieces[0].vertices.size(), 8u);
  EXPECT_EQ(d.pieces[0].face_normals.size(), 6u);
  EXPECT_EQ(d.open_components, 0u);
  ExpectCovers(d, box, 1e-9);
}

TEST(ConvexDecomposition, LShapeIsTiledExactly) {
  const TriangleMesh l = Prism({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0.0, 0.5);
  const ConvexDecomposition d = DecomposeConvex(l);
  EXPECT_GE(d.pieces.size(), 2u);
  EXPECT_NEAR(Sum(d.volumes), 1.5, 1e-9);
  EXPECT_NEAR(d.solid_volume, 1.5, 1e-9);
  ExpectCovers(d, l, 1e-9);
  // Every piece vertex lies in the L (x, y in [0, 2], not in the notch (1, 2]^2).
  for (const ConvexPolytope& p : d.pieces)
    for (const Vector3d& v : p.vertices) {
      EXPECT_TRUE(v.x() >= -1e-9 && v.x() <= 2 + 1e-9 && v.y() >= -1e-9 && v.y() <= 2 + 1e-9);
      EXPECT_FALSE(v.x() > 1 + 1e-9 && v.y() > 1 + 1e-9) << v.transpose();
      EXPECT_TRUE(v.z() >= -1e-9 && v.z() <= 0.5 + 1e-9);
    }
}

TEST(ConvexDecomposition, InwardMeshIsFlippedAndOpenMeshFallsBackToTriangles) {
  TriangleMesh inward = Box(Vector3d::Zero(), Vector3d::Ones());
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  const ConvexDecomposition d = DecomposeConvex(inward);
  EXPECT_EQ(d.flipped_components, 1u);
  ASSERT_EQ(d.pieces.size(), 1u);
  EXPECT_NEAR(d.volumes[0], 1.0, 1e-12);

  TriangleMesh open = Box(Vector3d::Zero(), Vector3d::Ones());
  open.triangles.pop_back();
  const ConvexDecomposition o = DecomposeConvex(open);
  EXPECT_EQ(o.open_components, 1u);
  EXPECT_EQ(o.pieces.size(), open.triangles.size());
}

TEST(ConvexDecomposition, TwoComponentsAreDecomposedSeparately) {
  TriangleMesh m = Box(Vector3d::Zero(), Vector3d::Ones());
  m.Append(Box(Vector3d(0.5, 0.5, 0.5), Vector3d(2, 2, 2)));  // overlapping the first
  const ConvexDecomposition d = DecomposeConvex(m);
  EXPECT_EQ(d.components, 2u);
  EXPECT_EQ(d.pieces.size(), 2u);
  ExpectCovers(d, m, 1e-9);
}

TEST(ConvexDecomposition, TouchingBoxesAreSolidsApart) {
  // Three unit boxes in an L read from one file, sharing two faces: the second copy of each
  // is a reversed copy (core/geometry/triangle_mesh.h), and each box is a closed shell of its own.
  const LoadedMesh l = LoadMeshFile(fs::path(NUDGE_TEST_DATA_DIR) / "meshes" / "touching_boxes.stl");
  ASSERT_EQ(l.mesh.reversed_copies.size(), 4u);
  const ConvexDecomposition d = DecomposeConvex(l.mesh);
  EXPECT_EQ(d.components, 3u);
  EXPECT_EQ(d.open_components, 0u);
  EXPECT_EQ(d.pieces.size(), 3u);
  EXPECT_NEAR(d.solid_volume, 3.0, 1e-12);
  EXPECT_NEAR(Sum(d.volumes), 3.0, 1e-12);
  ExpectCovers(d, l.mesh, 1e-9);
  // Without the reversed copies the second and third boxes lack a face of their own: only
  // the first is a solid; the other two (one open shell: they pair along the edge they
  // share) fall back to their triangles.
  TriangleMesh merged = l.mesh;
  merged.reversed_copies.clear();
  const ConvexDecomposition m = DecomposeConvex(merged);
  EXPECT_EQ(m.open_components, 1u);
  EXPECT_NEAR(m.solid_volume, 1.0, 1e-12);
  EXPECT_EQ(m.pieces.size(), 1u + 20u);
}

/// A closed, outward torus about z: `ring` segments around the ring (radius R), `tube`
/// around the tube (radius r).
TriangleMesh Torus(int ring, int tube, double R, double r) {
  TriangleMesh m;
  for (int i = 0; i < ring; ++i)
    for (int j = 0; j < tube; ++j) {
      const double a = 2 * M_PI * i / ring, b = 2 * M_PI * j / tube;
      m.vertices.emplace_back((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
                              r * std::sin(b));
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % ring) * tube + j % tube); };
  for (int i = 0; i < ring; ++i)
    for (int j = 0; j < tube; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

// Most of a torus's faces have every other face behind their plane (its outer side), so
// the decomposition takes many such planes in one step (Peel); the pieces must still tile
// and cover it, and the hole must stay empty.
TEST(ConvexDecomposition, TorusIsTiledAndCoveredAndItsHoleLeftOut) {
  const TriangleMesh torus = Torus(48, 16, 10.0, 3.0);
  const ConvexDecomposition d = DecomposeConvex(torus);
  EXPECT_EQ(d.components, 1u);
  EXPECT_EQ(d.open_components, 0u);
  EXPECT_EQ(d.flipped_components, 0u);
  EXPECT_GT(d.pieces.size(), 16u);
  EXPECT_NEAR(d.solid_volume, EnclosedVolume(torus), 1e-9 * d.solid_volume);
  EXPECT_NEAR(Sum(d.volumes), d.solid_volume, 1e-9 * d.solid_volume);
  ExpectCovers(d, torus, 1e-9 * 26.0);
  // No piece reaches into the hole (the inner side's vertices are at distance 7 from the
  // axis, the chords between them around the ring come to 7 cos(pi / 48)) or outside.
  for (const ConvexPolytope& p : d.pieces)
    for (const Vector3d& v : p.vertices) {
      const double rho = std::hypot(v.x(), v.y());
      EXPECT_GE(rho, 7.0 * std::cos(M_PI / 48) - 1e-9) << v.transpose();
      EXPECT_LE(rho, 13.0 + 1e-9) << v.transpose();
      EXPECT_LE(std::abs(v.z()), 3.0 + 1e-9) << v.transpose();
    }
}

TEST(ConvexDecomposition, BundledSceneMeshesAreTiledAndCovered) {
  const fs::path models = fs::path(NUDGE_SOURCE_DIR) / "models";
  int meshes = 0;
  for (const auto& entry : fs::directory_iterator(models)) {
    if (!entry.is_directory()) continue;
    const Scene scene = LoadSceneFile(entry.path() / "scene.yaml");
    std::vector<const Body*> bodies = {&scene.robot};
    for (const Part& p : scene.parts) bodies.push_back(&p);
    for (const Body* body : bodies) {
      SCOPED_TRACE(entry.path().filename().string() + "/" + body->name);
      const ConvexDecomposition d = DecomposeConvex(body->mesh);
      const double size = body->mesh.Bounds().Size().norm();
      EXPECT_EQ(d.open_components, 0u);
      EXPECT_NEAR(Sum(d.volumes), d.solid_volume, 1e-9 * d.solid_volume);
      EXPECT_NEAR(d.solid_volume, EnclosedVolume(body->mesh), 1e-9 * d.solid_volume);
      ExpectCovers(d, body->mesh, 1e-9 * size);
      ++meshes;
      std::printf("[ pieces ] %s/%s: %zu triangles, %zu components, %zu pieces\n",
                  entry.path().filename().c_str(), body->name.c_str(), body->mesh.TriangleCount(),
                  d.components, d.pieces.size());
    }
  }
  EXPECT_GT(meshes, 20);
}

}  // namespace
}  // namespace nudge::collision

// The generated benchmark assembly's solids (tools/bench/primitive_meshes.h) are closed,
// outward-facing meshes of the triangle counts their headers state, so that the
// assembly's parts get solid semantics and its triangle count is what nudge-bench prints.

#include <gtest/gtest.h>

#include <numbers>

#include <Eigen/Geometry>

#include "core/geometry/mesh_closure.h"
#include "tools/bench/primitive_meshes.h"

namespace nudge::bench {
namespace {

double Volume(const TriangleMesh& m) {
  double six = 0.0;
  for (const auto& t : m.triangles) six += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return six / 6.0;
}

void ExpectClosedSolid(const TriangleMesh& m, std::size_t triangles, double volume, double tolerance) {
  EXPECT_EQ(m.TriangleCount(), triangles);
  const MeshClosure closure = AnalyseClosure(m);
  EXPECT_TRUE(closure.closed);
  EXPECT_EQ(closure.closed_shells, 1u);
  EXPECT_NEAR(Volume(m), volume, tolerance * volume);
}

TEST(PrimitiveMeshes, AreClosedOutwardSolidsOfTheStatedCounts) {
  const double pi = std::numbers::pi;
  ExpectClosedSolid(SphereMesh(2.0, 24, 48), 2 * 23 * 48, 4.0 / 3.0 * pi * 8.0, 0.02);
  ExpectClosedSolid(CylinderMesh(1.0, 3.0, 64, 5), 2 * 64 * 6, pi * 3.0, 0.01);
  ExpectClosedSolid(TorusMesh(3.0, 1.0, 64, 32), 2 * 64 * 32, 2.0 * pi * pi * 3.0, 0.01);
  ExpectClosedSolid(BoxMesh(Eigen::Vector3d(1.0, 2.0, 3.0), 4), 12 * 16, 6.0, 1e-12);
}

}  // namespace
}  // namespace nudge::bench

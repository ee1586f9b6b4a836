#include "core/geometry/triangle_mesh.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

namespace nudge {
namespace {

// A unit right tetrahedron with outward windings.
TriangleMesh Tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// Signed volume by the divergence theorem: positive for outward windings.
double SignedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

TEST(TriangleMesh, BoundsAndRadius) {
  TriangleMesh m = Tetrahedron();
  m.vertices.push_back({100, 100, 100});  // unused by any triangle: must not count
  const Aabb box = m.Bounds();
  EXPECT_EQ(box.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(box.max, Eigen::Vector3d(1, 1, 1));
  EXPECT_DOUBLE_EQ(m.RadiusAbout(), 1.0);
  EXPECT_DOUBLE_EQ(m.RadiusAbout(Eigen::Vector3d(1, 1, 1)), std::sqrt(3.0));
}

TEST(TriangleMesh, EmptyBoundsAreEmpty) {
  const TriangleMesh m;
  EXPECT_TRUE(m.Bounds().Empty());
  EXPECT_EQ(m.Bounds().Size(), Eigen::Vector3d::Zero());
}

TEST(TriangleMesh, AppendRenumbersVertices) {
  TriangleMesh a = Tetrahedron();
  TriangleMesh b = Tetrahedron();
  b.Recentre(Eigen::Vector3d(-5, 0, 0));  // moves b to x in [5, 6]
  a.Append(b);
  ASSERT_EQ(a.TriangleCount(), 8u);
  EXPECT_EQ(a.triangles[4], (std::array<std::uint32_t, 3>{4, 6, 5}));
  EXPECT_EQ(a.vertices[a.triangles[7][0]], Eigen::Vector3d(6, 0, 0));
  EXPECT_DOUBLE_EQ(SignedVolume(a), 2.0 / 6.0);
}

TEST(TriangleMesh, ScaleKeepsOutwardWindingUnderMirroring) {
  TriangleMesh m = Tetrahedron();
  m.Scale(Eigen::Vector3d(2, 3, 4));
  EXPECT_NEAR(SignedVolume(m), 24.0 / 6.0, 1e-12);
  m.Scale(Eigen::Vector3d(-1, 1, 1));  // a mirror: windings must be swapped back
  EXPECT_NEAR(SignedVolume(m), 24.0 / 6.0, 1e-12);
  EXPECT_EQ(m.Bounds().min, Eigen::Vector3d(-2, 0, 0));
}

}  // namespace
}  // namespace nudge

#include <gtest/gtest.h>

#include "core/mesh_closure.h"

namespace nudge {
namespace {

TriangleMesh Tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshClosure, TetrahedronIsClosed) {
  const MeshClosure c = AnalyseClosure(Tetrahedron());
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.edges, 6u);
  EXPECT_EQ(c.boundary_edges, 0u);
  EXPECT_EQ(c.components, 1u);
}

TEST(MeshClosure, MissingFaceMakesItOpen) {
  TriangleMesh m = Tetrahedron();
  m.triangles.pop_back();
  const MeshClosure c = AnalyseClosure(m);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.boundary_edges, 3u);
}

TEST(MeshClosure, UnweldedVerticesAreWeldedByPosition) {
  // Every triangle with its own three vertices, as STL files store them.
  const TriangleMesh t = Tetrahedron();
  TriangleMesh soup;
  for (const auto& tri : t.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    for (auto i : tri) soup.vertices.push_back(t.vertices[i]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  EXPECT_TRUE(AnalyseClosure(soup).closed);
}

TEST(MeshClosure, DoubledTrianglesCountOnceAndTwoSolidsAreTwoComponents) {
  TriangleMesh m = Tetrahedron();
  const TriangleMesh t = Tetrahedron();
  for (const auto& tri : t.triangles) m.triangles.push_back({tri[0], tri[2], tri[1]});  // reversed copies
  EXPECT_TRUE(AnalyseClosure(m).closed);
  // A doubled open sheet stays open.
  TriangleMesh sheet;
  sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_FALSE(AnalyseClosure(sheet).closed);
  TriangleMesh two = Tetrahedron();
  TriangleMesh other = Tetrahedron();
  for (auto& v : other.vertices) v.x() += 5;
  two.Append(other);
  const MeshClosure c = AnalyseClosure(two);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.components, 2u);
}

TEST(MeshClosure, TJunctionIsOpen) {
  // A square split into two triangles on top, three below (a vertex in the middle of an
  // edge of the top): the split edge is shared by one top triangle and two bottom ones.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 1}, {1, 4, 2}, {0, 3, 2}};
  EXPECT_FALSE(AnalyseClosure(m).closed);
}

TEST(MeshClosure, EmptyMeshIsOpen) { EXPECT_FALSE(AnalyseClosure(TriangleMesh{}).closed); }

}  // namespace
}  // namespace nudge

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/mesh_closure.h"
#include "tests/core/box_scenes.h"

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
  EXPECT_EQ(AnalyseClosure(m).shells, 1u) << "the inward copy is the same shell";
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

// Boxes written one after another, as exporters write a multi-body part (each box its own
// vertices); boxes that touch share a face, which then appears once with each winding.
TriangleMesh BoxUnion(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& boxes) {
  TriangleMesh m;
  for (const auto& [lo, hi] : boxes) m.Append(testing::Box(lo, hi));
  return m;
}

/// The mesh as the loader leaves it: a triangle repeating an earlier one with the other
/// winding moved to reversed_copies.
TriangleMesh AsLoaded(const TriangleMesh& soup) {
  TriangleMesh m;
  m.vertices = soup.vertices;
  std::vector<std::array<double, 9>> seen;
  for (const auto& t : soup.triangles) {
    std::array<std::array<double, 3>, 3> corners;
    for (int k = 0; k < 3; ++k) corners[k] = {soup.vertices[t[k]].x(), soup.vertices[t[k]].y(), soup.vertices[t[k]].z()};
    std::sort(corners.begin(), corners.end());
    std::array<double, 9> key;
    for (int k = 0; k < 9; ++k) key[k] = corners[k / 3][k % 3];
    const bool repeat = std::find(seen.begin(), seen.end(), key) != seen.end();
    (repeat ? m.reversed_copies : m.triangles).push_back(t);
    seen.push_back(key);
  }
  return m;
}

TEST(MeshClosure, TwoBoxesSharingAFaceAreTwoClosedShells) {
  const TriangleMesh two = BoxUnion({{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}});
  for (const TriangleMesh& m : {two, AsLoaded(two)}) {
    const MeshClosure c = AnalyseClosure(m);
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.shells, 2u);
    EXPECT_EQ(c.closed_shells, 2u);
    EXPECT_EQ(c.boundary_edges, 0u);
    ASSERT_EQ(c.shell_of.size(), 24u);
    // The first box's triangles come first; the second box's shared face is its
    // reversed copies in the loaded form.
    for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(c.shell_of[i], i < 12 ? 0u : 1u) << i;
  }
  const TriangleMesh loaded = AsLoaded(two);
  EXPECT_EQ(loaded.reversed_copies.size(), 2u);
  // Without the reversed copies (what merging them used to leave) the second box lacks its
  // face: the shared face's rim is used by three triangles, and the first box's two pair.
  TriangleMesh merged = loaded;
  merged.reversed_copies.clear();
  const MeshClosure m = AnalyseClosure(merged);
  EXPECT_FALSE(m.closed);
  EXPECT_EQ(m.shells, 2u);
  EXPECT_EQ(m.closed_shells, 1u);
  EXPECT_TRUE(m.shell_closed[m.shell_of[0]]);
  EXPECT_EQ(m.boundary_edges, 4u);
}

TEST(MeshClosure, ThreeBoxesInAnLAreThreeShells) {
  const TriangleMesh l = AsLoaded(BoxUnion({{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}, {{0, 1, 0}, {1, 2, 1}}}));
  EXPECT_EQ(l.reversed_copies.size(), 4u);
  const MeshClosure c = AnalyseClosure(l);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.shells, 3u);
  EXPECT_EQ(c.components, 1u);  // one piece through shared vertices
  // A stack of boxes sharing faces in z, and a box touching another only along an edge.
  EXPECT_EQ(AnalyseClosure(BoxUnion({{{0, 0, 0}, {1, 1, 1}}, {{0, 0, 1}, {1, 1, 2}}, {{0, 0, 2}, {1, 1, 3}}})).closed_shells, 3u);
  const MeshClosure edge = AnalyseClosure(BoxUnion({{{0, 0, 0}, {1, 1, 1}}, {{1, 1, 0}, {2, 2, 1}}}));
  EXPECT_TRUE(edge.closed);
  EXPECT_EQ(edge.shells, 2u);
}

TEST(MeshClosure, ShellsDoNotDependOnTheFrame) {
  // The L turned and moved arbitrarily (coordinates no longer exact): the faces a shared
  // face is ordered against around its rim are then at rounded angles, its two copies still
  // at one.
  const TriangleMesh l = AsLoaded(BoxUnion({{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}, {{0, 1, 0}, {1, 2, 1}}}));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d shift(100 * g(rng), 100 * g(rng), 100 * g(rng));
    TriangleMesh moved = l;
    for (auto& v : moved.vertices) v = q * v + shift;
    const MeshClosure c = AnalyseClosure(moved);
    ASSERT_TRUE(c.closed) << trial;
    ASSERT_EQ(c.closed_shells, 3u) << trial;
  }
}

TEST(MeshClosure, AClosedShellAndAnOpenSheetAreOneOfEach) {
  TriangleMesh m = testing::Box({0, 0, 0}, {1, 1, 1});
  TriangleMesh sheet;
  sheet.vertices = {{3, 0, 0}, {4, 0, 0}, {4, 1, 0}, {3, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.Append(sheet);
  const MeshClosure c = AnalyseClosure(m);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.shells, 2u);
  EXPECT_EQ(c.closed_shells, 1u);
  EXPECT_EQ(c.boundary_edges, 4u);
  EXPECT_TRUE(c.shell_closed[c.shell_of[0]]);
  EXPECT_FALSE(c.shell_closed[c.shell_of[12]]);
  // A fin along one edge of the box: three triangles meet there; the box's two pair.
  TriangleMesh fin = testing::Box({0, 0, 0}, {1, 1, 1});
  const auto base = static_cast<std::uint32_t>(fin.vertices.size());
  fin.vertices.push_back({1, 1, 0});
  fin.vertices.push_back({1, 1, 1});
  fin.vertices.push_back({2, 2, 0.5});
  fin.triangles.push_back({base, base + 1, base + 2});
  const MeshClosure f = AnalyseClosure(fin);
  EXPECT_EQ(f.shells, 2u);
  EXPECT_EQ(f.closed_shells, 1u);
  EXPECT_TRUE(f.shell_closed[f.shell_of[0]]);
}

TEST(MeshClosure, EmptyMeshIsOpen) { EXPECT_FALSE(AnalyseClosure(TriangleMesh{}).closed); }

}  // namespace
}  // namespace nudge

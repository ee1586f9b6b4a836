// MeshTree: the tree's invariants (every triangle in exactly one leaf, every box holding its
// subtree, a balanced depth), welding and the removal of repeats and degenerate
// triangles, counted by hand, and point containment on a closed box and per closed shell.

#include "collision/mesh_tree.h"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "tests/collision/test_scenes.h"

namespace nudge::collision {
namespace {

/// A grid of n x n unit squares in the plane z = 0.5 * sin(x + y) (2 n^2 triangles), each
/// square's two triangles sharing vertices with its neighbours.
TriangleMesh WavyGrid(int n) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.emplace_back(i, j, 0.5 * std::sin(0.3 * (i + j)));
  const auto v = [n](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

/// Subtree of node i: the nodes [i, end) in depth-first order; returns end and checks that
/// every corner below lies in node i's box (and in the root's axis-aligned box).
std::size_t CheckSubtree(const MeshTree& tree, std::size_t i, int depth, int& max_depth,
                         std::vector<int>& leaf_count) {
  const TreeNode& node = tree.Nodes()[i];
  max_depth = std::max(max_depth, depth);
  std::size_t end = i + 1;
  if (node.Leaf()) {
    EXPECT_GE(node.count, 1) << "node " << i;
    EXPECT_LE(node.count, kLeafTriangles) << "node " << i;
    for (std::int32_t t = node.triangle; t < node.triangle + node.count; ++t) ++leaf_count.at(static_cast<std::size_t>(t));
  } else {
    EXPECT_EQ(node.triangle, -1);
    const std::size_t first_end = CheckSubtree(tree, i + 1, depth + 1, max_depth, leaf_count);
    EXPECT_EQ(static_cast<std::size_t>(node.second_child), first_end) << "node " << i;
    end = CheckSubtree(tree, first_end, depth + 1, max_depth, leaf_count);
  }
  for (std::size_t j = i; j < end; ++j) {
    const TreeNode& below = tree.Nodes()[j];
    if (!below.Leaf()) continue;
    for (int k = 0; k < 3 * below.count; ++k) {
      const Eigen::Vector3d p = tree.Corner(static_cast<std::size_t>(below.triangle + k / 3), k % 3);
      if (i == 0) {
        EXPECT_TRUE(((p - tree.RootCentre()).cwiseAbs().array() <= tree.RootHalf().array()).all());
      }
      const Eigen::Vector3d q = node.axes.transpose() * (p - node.box_centre);
      EXPECT_TRUE((q.cwiseAbs().array() <= node.box_half.array()).all()) << "node " << i;
    }
  }
  return end;
}

TEST(MeshTree, EveryTriangleInOneLeafAndEveryBoxHoldsItsSubtree) {
  for (int n : {1, 3, 10, 40}) {
    const TriangleMesh mesh = WavyGrid(n);
    const MeshTree tree(mesh);
    const std::size_t triangles = mesh.triangles.size();
    ASSERT_EQ(tree.TriangleCount(), triangles);
    EXPECT_EQ(tree.Vertices().size(), static_cast<std::size_t>((n + 1) * (n + 1)));
    const auto leaves = static_cast<std::size_t>(
        std::count_if(tree.Nodes().begin(), tree.Nodes().end(), [](const TreeNode& x) { return x.Leaf(); }));
    EXPECT_EQ(tree.Nodes().size(), 2 * leaves - 1);  // a binary tree
    EXPECT_GE(leaves * kLeafTriangles, triangles);
    std::vector<int> leaf_count(triangles, 0);
    int max_depth = 0;
    EXPECT_EQ(CheckSubtree(tree, 0, 0, max_depth, leaf_count), tree.Nodes().size());
    for (std::size_t t = 0; t < triangles; ++t) EXPECT_EQ(leaf_count[t], 1) << "triangle " << t;
    // Centre splits of an even grid halve it; the bottom-up ranges (128 triangles) add a
    // few levels, the leaves of up to kLeafTriangles take two off.
    const int log2n = static_cast<int>(std::ceil(std::log2(static_cast<double>(triangles))));
    EXPECT_GE(max_depth, log2n - 2);
    EXPECT_LE(max_depth, 2 * log2n + 4) << triangles << " triangles";
  }
}

TEST(MeshTree, RepeatsAndDegenerateTrianglesAreDroppedAndCounted) {
  TriangleMesh mesh = WavyGrid(2);  // 8 triangles
  mesh.triangles.push_back(mesh.triangles[0]);                                  // repeat
  const auto t = mesh.triangles[1];
  mesh.triangles.push_back({t[0], t[2], t[1]});                                 // opposite winding
  mesh.triangles.push_back({t[0], t[0], t[1]});                                 // two corners equal
  mesh.vertices.push_back(mesh.vertices[0]);                                    // a copy, welded
  mesh.triangles.push_back({t[0], static_cast<std::uint32_t>(mesh.vertices.size() - 1), t[1]});
  const MeshTree tree(mesh);
  EXPECT_EQ(tree.TriangleCount(), 8u);
  EXPECT_EQ(tree.DuplicatesRemoved(), 2u);
  EXPECT_EQ(tree.DegeneratesRemoved(), 2u);
  EXPECT_EQ(tree.Vertices().size(), 9u);
}

TEST(MeshTree, ContainsPointOfAClosedBox) {
  TriangleMesh box;
  for (int i = 0; i < 8; ++i) box.vertices.emplace_back(i & 1 ? 2.0 : -2.0, i & 2 ? 1.0 : -1.0, i & 4 ? 3.0 : -3.0);
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const MeshTree tree(box);
  ASSERT_TRUE(tree.Closed());
  EXPECT_TRUE(tree.ContainsPoint({0, 0, 0}));
  EXPECT_TRUE(tree.ContainsPoint({1.9, -0.9, 2.9}));
  EXPECT_TRUE(tree.ContainsPoint({2.0, 0.0, 0.0}));  // on the surface counts as inside
  EXPECT_FALSE(tree.ContainsPoint({2.1, 0, 0}));
  EXPECT_FALSE(tree.ContainsPoint({0, 0, -3.5}));
  EXPECT_FALSE(tree.ContainsPoint({5, 5, 5}));
}

/// The closed box [lo, hi] (testing::BoxMesh: faces split alike in every box, so boxes
/// that touch share the triangles of their common face).
TriangleMesh ShellBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return testing::BoxMesh(0.5 * (hi - lo), 0.5 * (hi + lo));
}

TEST(MeshTree, ContainsPointPerClosedShell) {
  {  // Two boxes sharing the face x = 1, in the loader's form: b's copy of it set aside.
    TriangleMesh two = ShellBox({0, 0, 0}, {1, 1, 1});
    TriangleMesh b = ShellBox({1, 0, 0}, {2, 1, 1});
    const auto offset = static_cast<std::uint32_t>(two.vertices.size());
    for (std::size_t t = 0; t < b.triangles.size(); ++t) {
      const auto& tri = b.triangles[t];
      const std::array<std::uint32_t, 3> moved{tri[0] + offset, tri[1] + offset, tri[2] + offset};
      (t == 4 || t == 5 ? two.reversed_copies : two.triangles).push_back(moved);  // b's -x face
    }
    two.vertices.insert(two.vertices.end(), b.vertices.begin(), b.vertices.end());
    const MeshTree tree(two);
    EXPECT_EQ(tree.TriangleCount(), 22u);
    EXPECT_EQ(tree.DuplicatesRemoved(), 2u);
    EXPECT_TRUE(tree.Closed());
    EXPECT_EQ(tree.Closure().closed_shells, 2u);
    EXPECT_TRUE(tree.ContainsPoint({0.5, 0.4, 0.3}));
    EXPECT_TRUE(tree.ContainsPoint({1.5, 0.4, 0.3}));
    EXPECT_TRUE(tree.ContainsPoint({1.0, 0.4, 0.3}));  // on the shared face
    EXPECT_FALSE(tree.ContainsPoint({2.5, 0.4, 0.3}));
    EXPECT_FALSE(tree.ContainsPoint({1.5, 1.4, 0.3}));
    // Merged into one copy, as the loader used to leave it: the second box lacks its face.
    TriangleMesh merged = two;
    merged.reversed_copies.clear();
    const MeshTree half_open(merged);
    EXPECT_FALSE(half_open.Closed());
    EXPECT_TRUE(half_open.ContainsPoint({0.5, 0.4, 0.3}));
    EXPECT_FALSE(half_open.ContainsPoint({1.5, 0.4, 0.3}));
  }
  {  // Two boxes overlapping in volume: the overlap is inside (parity over the whole soup
     // would call it outside).
    TriangleMesh two = ShellBox({0, 0, 0}, {2, 2, 2});
    two.Append(ShellBox({1, 0.5, 0.5}, {3, 2.5, 2.5}));
    const MeshTree tree(two);
    EXPECT_EQ(tree.Closure().closed_shells, 2u);
    EXPECT_TRUE(tree.ContainsPoint({1.5, 1.0, 1.0}));
    EXPECT_TRUE(tree.ContainsPoint({0.5, 1.0, 1.0}));
    EXPECT_TRUE(tree.ContainsPoint({2.5, 1.0, 1.0}));
    EXPECT_FALSE(tree.ContainsPoint({2.5, 0.2, 1.0}));
  }
  {  // A closed box and an open sheet through it: the sheet counts for no crossing.
    TriangleMesh mixed = ShellBox({0, 0, 0}, {1, 1, 1});
    TriangleMesh sheet;
    sheet.vertices = {{-2, -2, 0.5}, {3, -2, 0.5}, {3, 3, 0.5}, {-2, 3, 0.5}};
    sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
    mixed.Append(sheet);
    const MeshTree tree(mixed);
    EXPECT_FALSE(tree.Closed());
    EXPECT_TRUE(tree.Solid());
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.3, 0.6, 0.2), Eigen::Vector3d(0.3, 0.6, 0.8)})
      EXPECT_TRUE(tree.ContainsPoint(p)) << p.transpose();
    EXPECT_FALSE(tree.ContainsPoint({2.0, 0.5, 0.2}));
    EXPECT_FALSE(tree.ContainsPoint({2.0, 0.5, 0.5}));  // on the sheet: a surface, not a solid
  }
}

}  // namespace
}  // namespace nudge::collision

// Tests of the cleanup of a triangle soup (core/scene/mesh_cleanup.cpp): merging by exact
// equality, degenerate and duplicate triangles, renumbering; each answer counted by hand.

#include "core/scene/mesh_cleanup.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "core/util/input_error.h"

namespace nudge {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

/// The merged indices AddVertex gives the points, in order.
std::vector<std::uint32_t> AddAll(MeshCleaner& cleaner, std::initializer_list<Eigen::Vector3d> points) {
  std::vector<std::uint32_t> out;
  for (const Eigen::Vector3d& p : points) out.push_back(cleaner.AddVertex(p));
  return out;
}

TEST(MeshCleaner, MergesVerticesByExactEqualityWithNegativeZeroEqualToZero) {
  MeshCleaner cleaner("soup.stl", 6);
  const std::uint32_t a = cleaner.AddVertex({0.0, 0.0, 0.0});
  EXPECT_EQ(cleaner.AddVertex({-0.0, 0.0, -0.0}), a);
  const std::uint32_t b = cleaner.AddVertex({1.0, 0.0, 0.0});
  EXPECT_NE(b, a);
  EXPECT_NE(cleaner.AddVertex({1.0 + 1e-15, 0.0, 0.0}), b);  // close is not equal
  EXPECT_EQ(cleaner.AddVertex({1.0, 0.0, 0.0}), b);
}

TEST(MeshCleaner, DropsDegenerateTrianglesAndKeepsThinSlivers) {
  MeshCleaner cleaner("soup.stl", 12);
  MeshLoadStats stats;
  const std::vector<std::uint32_t> v = AddAll(cleaner, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0.5, 1e-9, 0}});
  const std::uint32_t o = v[0], x = v[1], x2 = v[2], sliver = v[3];
  cleaner.AddTriangle({o, x, x2}, stats);      // collinear corners
  cleaner.AddTriangle({o, x, x}, stats);       // a repeated corner
  cleaner.AddTriangle({o, x, sliver}, stats);  // height 1e-9 of its length: kept
  EXPECT_EQ(stats.degenerate_dropped, 2u);
  EXPECT_EQ(cleaner.TriangleCount(), 1u);
  const TriangleMesh mesh = std::move(cleaner).Finish();
  ASSERT_EQ(mesh.triangles.size(), 1u);
  // Only the vertices the kept triangle uses, in first-use order: x2 is gone.
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(0.5, 1e-9, 0));
}

TEST(MeshCleaner, MergesReversedCopiesOnceAndDropsExactOnes) {
  MeshCleaner cleaner("soup.stl", 18);
  MeshLoadStats stats;
  const std::vector<std::uint32_t> v = AddAll(cleaner, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const std::uint32_t a = v[0], b = v[1], c = v[2];
  cleaner.AddTriangle({a, b, c}, stats);
  cleaner.AddTriangle({b, c, a}, stats);  // a rotation: the same winding
  cleaner.AddTriangle({a, c, b}, stats);  // reversed: set aside
  cleaner.AddTriangle({c, b, a}, stats);  // reversed again: counted, not set aside twice
  EXPECT_EQ(stats.exact_duplicates_dropped, 1u);
  EXPECT_EQ(stats.opposite_duplicates_merged, 2u);
  const TriangleMesh mesh = std::move(cleaner).Finish();
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  ASSERT_EQ(mesh.reversed_copies.size(), 1u);
  EXPECT_EQ(mesh.reversed_copies[0], (Triangle{0, 2, 1}));
}

TEST(MeshCleaner, RenumbersInFirstUseOrderAcrossGrowth) {
  // More vertices and triangles than the estimate: the tables grow and keep every entry.
  MeshCleaner cleaner("grid.obj", 0);
  MeshLoadStats stats;
  const int n = 40;
  std::vector<std::uint32_t> id;
  for (int i = n; i-- > 0;)  // added last to first, used first to last
    for (int j = 0; j < n; ++j) id.push_back(cleaner.AddVertex({double(i), double(j), 0.0}));
  const auto at = [&](int i, int j) { return id[static_cast<std::size_t>((n - 1 - i) * n + j)]; };
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      cleaner.AddTriangle({at(i, j), at(i + 1, j), at(i + 1, j + 1)}, stats);
      cleaner.AddTriangle({at(i, j), at(i + 1, j + 1), at(i, j + 1)}, stats);
    }
  EXPECT_EQ(cleaner.AddVertex({3.0, 7.0, 0.0}), at(3, 7));
  const TriangleMesh mesh = std::move(cleaner).Finish();
  EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(2 * (n - 1) * (n - 1)));
  EXPECT_EQ(mesh.vertices.size(), static_cast<std::size_t>(n * n));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh.vertices[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(mesh.vertices[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(stats.degenerate_dropped + stats.exact_duplicates_dropped + stats.opposite_duplicates_merged, 0u);
}

}  // namespace
}  // namespace nudge

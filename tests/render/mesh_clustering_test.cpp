// Vertex clustering to a triangle count: kept when small enough, else within the count and
// the mesh's box, repeats merged.

#include "render/mesh_clustering.h"

#include <atomic>

#include <gtest/gtest.h>

#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

using test::Sheet;

TEST(MeshClustering, ASmallMeshIsKept) {
  const TriangleMesh box = test::Box({0, 0, 0}, {1, 2, 3});
  const ClusteredMesh same = ClusterToTriangleCount(box, 12);
  EXPECT_EQ(same.cell, 0.0);
  EXPECT_EQ(same.mesh.triangles, box.triangles);
}

TEST(MeshClustering, ALargeMeshFitsItsCountAndItsBox) {
  const TriangleMesh sheet = Sheet(100);  // 20000 triangles on [-0.5, 0.5]^2
  for (const std::size_t target : {5000u, 500u, 10u}) {
    const ClusteredMesh c = ClusterToTriangleCount(sheet, target);
    EXPECT_LE(c.mesh.TriangleCount(), target);
    EXPECT_GT(c.mesh.TriangleCount(), target / 4) << "the grid should be about the finest that fits";
    EXPECT_GT(c.cell, 0.0);
    const Aabb box = c.mesh.Bounds();
    EXPECT_GE(box.min.minCoeff(), -0.5 - 1e-12);
    EXPECT_LE(box.max.maxCoeff(), 0.5 + 1e-12);
    for (const auto& t : c.mesh.triangles)
      EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
  }
}

// Polled inside one grid's pass, not only between grids: a million triangles take seconds.
TEST(MeshClustering, AReachedStopThrowsWithinTheFirstGrid) {
  const TriangleMesh sheet = Sheet(200);  // 80,000 triangles, 40,401 vertices
  std::atomic<bool> interrupt{true};
  EXPECT_THROW(ClusterToTriangleCount(sheet, 1000, StopSignal(&interrupt, std::nullopt)), StopRequested);
  interrupt = false;
  EXPECT_LE(ClusterToTriangleCount(sheet, 1000, StopSignal(&interrupt, std::nullopt)).mesh.TriangleCount(), 1000u);
}

TEST(MeshClustering, RepeatedTrianglesAreKeptOnce) {
  TriangleMesh doubled = Sheet(4);  // 32 triangles, each twice, once wound the other way
  const std::size_t n = doubled.triangles.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = doubled.triangles[i];
    doubled.triangles.push_back({t[0], t[2], t[1]});
  }
  const ClusteredMesh c = ClusterToTriangleCount(doubled, 40);
  EXPECT_LE(c.mesh.TriangleCount(), 40u);
  EXPECT_EQ(c.mesh.TriangleCount(), 32u);  // a grid as fine as the sheet's: only the repeats go
}

}  // namespace
}  // namespace nudge::render

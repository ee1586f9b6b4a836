// core/geometry/mesh_erosion.h on boxes, whose answers are exact: a box's corners move
// along their diagonals, and 2 V / A of the box [-a, a]^3 is 2 (8 a^3) / (24 a^2) = 2 a / 3.

#include "core/geometry/mesh_erosion.h"

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::Box;

TriangleMesh Reversed(TriangleMesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

TEST(MeshErosion, TwiceVolumeOverAreaOfBoxes) {
  EXPECT_NEAR(TwiceVolumeOverArea(Box({-1, -1, -1}, {1, 1, 1})), 2.0 / 3.0, 1e-12);
  // Wound inwards: the same (each group is wound to a positive volume).
  EXPECT_NEAR(TwiceVolumeOverArea(Reversed(Box({-1, -1, -1}, {1, 1, 1}))), 2.0 / 3.0, 1e-12);
  // A plate 0.2 thick, 10 x 10: V = 20, A = 2 * 100 + 4 * 2 = 208.
  EXPECT_NEAR(TwiceVolumeOverArea(Box({0, 0, 0}, {10, 10, 0.2})), 40.0 / 208.0, 1e-12);
  // Two boxes, one wound each way: |V| summed, 2 (8 + 1) / (24 + 6).
  TriangleMesh two = Box({-1, -1, -1}, {1, 1, 1});
  two.Append(Reversed(Box({5, 5, 5}, {6, 6, 6})));
  EXPECT_NEAR(TwiceVolumeOverArea(two), 18.0 / 30.0, 1e-12);
  EXPECT_EQ(TwiceVolumeOverArea(TriangleMesh{}), 0.0);
}

TEST(MeshErosion, BoxCornersMoveInwardsAlongTheirDiagonals) {
  const double d = 0.3;
  const double moved = 1.0 - d / std::sqrt(3.0);  // each corner's normal is the mean of three faces'
  for (const bool reversed : {false, true}) {
    SCOPED_TRACE(reversed ? "wound inwards" : "wound outwards");
    TriangleMesh box = Box({-1, -1, -1}, {1, 1, 1});
    if (reversed) box = Reversed(box);
    box.reversed_copies = {{0, 1, 2}};
    const TriangleMesh eroded = ErodeMesh(box, d);
    ASSERT_EQ(eroded.vertices.size(), box.vertices.size());
    EXPECT_EQ(eroded.triangles, box.triangles);
    EXPECT_EQ(eroded.reversed_copies, box.reversed_copies);
    for (std::size_t i = 0; i < box.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(eroded.vertices[i][k], moved * box.vertices[i][k], 1e-12) << i;
  }
}

TEST(MeshErosion, DuplicatedVerticesMoveTogetherAndZeroKeepsTheMesh) {
  // The box with every triangle on vertices of its own (a soup, as STL gives): welded first.
  const TriangleMesh indexed = Box({-1, -1, -1}, {1, 1, 1});
  TriangleMesh soup;
  for (const auto& t : indexed.triangles) {
    const auto first = static_cast<std::uint32_t>(soup.vertices.size());
    for (const std::uint32_t v : t) soup.vertices.push_back(indexed.vertices[v]);
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  const TriangleMesh eroded = ErodeMesh(soup, 0.3);
  const double moved = 1.0 - 0.3 / std::sqrt(3.0);
  for (std::size_t i = 0; i < soup.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eroded.vertices[i][k], moved * soup.vertices[i][k], 1e-12) << i;
  EXPECT_EQ(ErodeMesh(soup, 0.0).vertices, soup.vertices);
}

// One eroder, several distances, after the mesh it was made from is gone (it keeps a copy:
// the sanitized build would report a read of the freed mesh).
TEST(MeshErosion, AnEroderOutlivesItsMeshAndErodesByEachDistance) {
  auto box = std::make_unique<TriangleMesh>(Box({-1, -1, -1}, {1, 1, 1}));
  const std::vector<Eigen::Vector3d> corners = box->vertices;
  const MeshEroder eroder(*box);
  box.reset();
  EXPECT_NEAR(eroder.TwiceVolumeOverArea(), 2.0 / 3.0, 1e-12);
  for (const double d : {0.0, 0.15, 0.6}) {
    const TriangleMesh eroded = eroder.Eroded(d);
    ASSERT_EQ(eroded.vertices.size(), corners.size());
    const double moved = 1.0 - d / std::sqrt(3.0);
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(eroded.vertices[i][k], moved * corners[i][k], 1e-12) << d << " " << i;
  }
}

}  // namespace
}  // namespace nudge

// Tests of core/geometry/vertex_weld.h against the std::map weld it replaced (the
// reference: a map from coordinates to the first index, which treats -0 and +0 as equal).

#include "core/geometry/vertex_weld.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace nudge {
namespace {

TEST(VertexWeld, AsTheMapDid) {
  // Points on a coarse grid (many repeats), some with -0 coordinates.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(-3, 3);
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i < 5000; ++i) {
    Eigen::Vector3d p(0.5 * cell(rng), 0.25 * cell(rng), cell(rng));
    for (int k = 0; k < 3; ++k)
      if (p[k] == 0.0 && i % 2 == 1) p[k] = -0.0;
    vertices.push_back(p);
  }
  std::map<std::array<double, 3>, std::uint32_t> first;
  std::vector<std::uint32_t> expected_first, expected_unique;
  std::vector<Eigen::Vector3d> expected_points;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& v = vertices[i];
    const auto [it, inserted] = first.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(i));
    expected_first.push_back(it->second);
    if (inserted) expected_points.push_back(v);
  }
  for (std::uint32_t f : expected_first) {  // first index -> position among the unique ones
    std::uint32_t rank = 0;
    for (std::uint32_t j = 0; j < f; ++j) rank += expected_first[j] == j ? 1 : 0;
    expected_unique.push_back(rank);
  }
  std::vector<std::uint32_t> weld;
  WeldByPosition(vertices, weld);
  EXPECT_EQ(weld, expected_first);
  std::vector<Eigen::Vector3d> unique;
  WeldByPosition(vertices, weld, &unique);
  EXPECT_EQ(weld, expected_unique);
  ASSERT_EQ(unique.size(), expected_points.size());
  EXPECT_EQ(unique.size(), first.size());
  for (std::size_t i = 0; i < unique.size(); ++i)
    for (int k = 0; k < 3; ++k)  // the first one's own bits, the sign of a zero too
      EXPECT_EQ(std::signbit(unique[i][k]), std::signbit(expected_points[i][k])) << i;
  for (std::size_t i = 0; i < unique.size(); ++i) EXPECT_EQ(unique[i], expected_points[i]);
}

TEST(VertexWeld, Empty) {
  std::vector<std::uint32_t> weld{1, 2};
  std::vector<Eigen::Vector3d> unique;
  WeldByPosition({}, weld, &unique);
  EXPECT_TRUE(weld.empty());
  EXPECT_TRUE(unique.empty());
}

}  // namespace
}  // namespace nudge

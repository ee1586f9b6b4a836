// SummariseDisplacements and DescribeDirection against hand-computed values.

#include "core/analysis/part_displacement.h"

#include <gtest/gtest.h>

#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::At;
using testing::BoxPart;
using testing::BoxScene;
using V = Eigen::Vector3d;

Scene ThreeParts() {
  // A passive part between the two active ones: offsets follow ActivePartIndices order.
  return BoxScene({1, 1, 1},
                  {BoxPart("a", {5, 0, 0}, {6, 1, 1}, 2.0), BoxPart("wall", {9, 0, 0}, {10, 1, 1}),
                   BoxPart("b", {-6, 0, 0}, {-5, 1, 1}, 1.5)},
                  {-1, -1, -1}, {1, 1, 1});
}

TEST(PartDisplacement, MaximumOverThePathWithItsVectorAndConfiguration) {
  const Scene scene = ThreeParts();
  const Path path = {At(0, 0, 0, {V::Zero(), V::Zero()}), At(0, 0, 1, {V(0, 1.2, 0), V(0.001, 0, 0)}),
                     At(0, 0, 2, {V(-0.6, 0, 0.8), V(0, 0, -0.002)}),  // |.| = 1 < 1.2
                     At(0, 0, 3, {V(0, -1.2, 0), V::Zero()})};         // a tie: the first is kept
  const auto parts = SummariseDisplacements(scene, path, 0.01);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "a");
  EXPECT_EQ(parts[0].part_index, 0u);
  EXPECT_EQ(parts[0].play, 2.0);
  EXPECT_DOUBLE_EQ(parts[0].max_displacement, 1.2);
  EXPECT_EQ(parts[0].displacement_at_max, V(0, 1.2, 0));
  EXPECT_EQ(parts[0].configuration_at_max, 1u);
  EXPECT_TRUE(parts[0].moved);
  EXPECT_EQ(parts[1].name, "b");
  EXPECT_EQ(parts[1].part_index, 2u);
  EXPECT_DOUBLE_EQ(parts[1].max_displacement, 0.002);
  EXPECT_EQ(parts[1].configuration_at_max, 2u);
  // Issue 22: "moved" is never compared with the resolution (the summary once said "world
  // did not move" of a path that used 0.83 of its play, resolution 1.97); a displacement
  // below the resolution is flagged instead.
  EXPECT_TRUE(parts[1].moved) << "0.002 is not zero";
  EXPECT_TRUE(parts[1].below_resolution) << "0.002 is below the resolution 0.01";
  EXPECT_FALSE(parts[0].below_resolution);
}

TEST(PartDisplacement, EmptyPathMovesNothing) {
  const auto parts = SummariseDisplacements(ThreeParts(), Path{}, 0.01);
  ASSERT_EQ(parts.size(), 2u);
  for (const auto& p : parts) {
    EXPECT_EQ(p.max_displacement, 0.0);
    EXPECT_EQ(p.displacement_at_max, V::Zero());
    EXPECT_FALSE(p.moved);
    EXPECT_FALSE(p.below_resolution);
  }
}

TEST(PartDisplacement, DirectionsInWords) {
  EXPECT_EQ(DescribeDirection(V(0, 1.62, 0)), "+y");
  EXPECT_EQ(DescribeDirection(V(-3, 0.2, 0.1)), "-x");
  EXPECT_EQ(DescribeDirection(V(0, 0, -1e-6)), "-z");
  // cos 26 deg = 0.8988 < 0.9: not dominant.
  EXPECT_EQ(DescribeDirection(V(std::cos(0.4538), std::sin(0.4538), 0)), "[0.899, 0.438, 0]");
  EXPECT_EQ(DescribeDirection(V(1, 1, 0)), "[0.707, 0.707, 0]");
  EXPECT_EQ(DescribeDirection(V(1, -1, 1)), "[0.577, -0.577, 0.577]");
  EXPECT_EQ(DescribeDirection(V::Zero()), "none");
}

}  // namespace
}  // namespace nudge

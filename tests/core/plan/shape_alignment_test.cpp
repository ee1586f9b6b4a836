// ShapeAlignment (core/plan/shape_alignment.h) on boxes whose principal axes are known: a
// box's surface covariance has the box's edges as eigenvectors, so a box turned in its own
// frame must be turned back by exactly that rotation.

#include "core/plan/shape_alignment.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace nudge {
namespace {

/// A closed box with half extents h, its corners turned by `turn` about the frame's origin.
TriangleMesh Box(const Eigen::Vector3d& h, const Eigen::Quaterniond& turn = Eigen::Quaterniond::Identity()) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(turn * Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
  const std::array<std::array<std::uint32_t, 4>, 6> faces{
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& f : faces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

double Degrees(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180.0 / std::numbers::pi;
}

const Eigen::Quaterniond kTurn21(Eigen::AngleAxisd(21.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));

TEST(ShapeAlignment, ARodTurnedInItsFrameIsTurnedBackOntoTheNearestAxis) {
  // bugtrap's case: a rod 11.8 long, 1.4 thick, lying 21 degrees off the frame's x axis.
  const std::optional<Eigen::Quaterniond> s = ShapeAlignment(Box({5.9, 0.7, 0.7}, kTurn21));
  ASSERT_TRUE(s.has_value());
  const Eigen::Vector3d rod_axis = kTurn21 * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((*s * rod_axis - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(Degrees(*s, Eigen::Quaterniond::Identity()), 21.0, 1e-6);  // the least turn
}

TEST(ShapeAlignment, ABoxWithThreeDistinctEdgesGetsItsWholeFrameBack) {
  const Eigen::Quaterniond turn =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
          .normalized();
  const std::optional<Eigen::Quaterniond> s = ShapeAlignment(Box({4.0, 2.0, 1.0}, turn));
  ASSERT_TRUE(s.has_value());
  EXPECT_LT(Degrees(*s * turn, Eigen::Quaterniond::Identity()), 1e-6);
}

TEST(ShapeAlignment, AShapeAlignedWithItsFrameOrWithoutAxesGivesNone) {
  EXPECT_FALSE(ShapeAlignment(Box({5.9, 0.7, 0.7})).has_value());  // aligned already
  EXPECT_FALSE(ShapeAlignment(Box({5.9, 0.7, 0.7}, Eigen::Quaterniond(Eigen::AngleAxisd(
                                                       0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()))))
                   .has_value());  // a quarter turn is aligned too
  EXPECT_FALSE(ShapeAlignment(Box({1.0, 1.0, 1.0}, kTurn21)).has_value());  // a cube: no axis
  EXPECT_FALSE(ShapeAlignment(TriangleMesh{}).has_value());
}

}  // namespace
}  // namespace nudge

#include "render/camera.h"

#include <cmath>

#include <gtest/gtest.h>

namespace nudge::render {
namespace {

std::vector<Eigen::Vector3d> SomePoints() {
  return {{-3, 1, 2}, {4, -2, 0.5}, {0, 5, -1}, {1, 1, 7}, {-2, -4, -3}, {6, 0, 1}};
}

// Projects the points and returns their pixel box.
Eigen::Vector4d PixelBox(const Camera& c, const std::vector<Eigen::Vector3d>& points, int w, int h) {
  Eigen::Vector4d box(1e300, 1e300, -1e300, -1e300);
  for (const auto& p : points) {
    const Eigen::Vector3d q = c.ToPixel(p, w, h);
    EXPECT_GT(q.z(), c.near) << "point in front of the near plane";
    EXPECT_LT(q.z(), c.far);
    box[0] = std::min(box[0], q.x());
    box[1] = std::min(box[1], q.y());
    box[2] = std::max(box[2], q.x());
    box[3] = std::max(box[3], q.y());
  }
  return box;
}

class FrameCameraTest : public ::testing::TestWithParam<Projection> {};

TEST_P(FrameCameraTest, PointsFillTheInnerRectangleExactly) {
  const int w = 1600, h = 1200;
  FramingOptions options;
  options.projection = GetParam();
  const FrameMargins& m = options.margins;
  for (const Eigen::Vector3d& view : {Eigen::Vector3d(-1, 1.3, -0.7), Eigen::Vector3d(0, 0, -1),
                                      Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.2, -1, 0.1)}) {
    const Eigen::Vector3d up = std::abs(view.normalized().z()) > 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    const Camera c = FrameCamera(SomePoints(), view, up, static_cast<double>(w) / h, options);
    const Eigen::Vector4d box = PixelBox(c, SomePoints(), w, h);
    const double tol = 1e-6 * w;
    EXPECT_GE(box[0], m.left * w - tol);
    EXPECT_GE(box[1], m.top * h - tol);
    EXPECT_LE(box[2], (1 - m.right) * w + tol);
    EXPECT_LE(box[3], (1 - m.bottom) * h + tol);
    // Tight on at least one pair of sides.
    const bool tight_x = std::abs(box[0] - m.left * w) < 1e-3 * w && std::abs(box[2] - (1 - m.right) * w) < 1e-3 * w;
    const bool tight_y = std::abs(box[1] - m.top * h) < 1e-3 * h && std::abs(box[3] - (1 - m.bottom) * h) < 1e-3 * h;
    EXPECT_TRUE(tight_x || tight_y) << box.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Projections, FrameCameraTest,
                         ::testing::Values(Projection::kOrthographic, Projection::kPerspective));

TEST(Camera, OrthographicProjectionByHand) {
  // Looking down -y from y = -10 at the origin, up +z, 2 units above and below the centre.
  Camera c;
  c.eye = {0, -10, 0};
  c.target = {0, 0, 0};
  c.up = {0, 0, 1};
  c.half_height = 2.0;
  c.near = 1;
  c.far = 20;
  // 200 x 100 image: 25 pixels per unit; +x to the right, +z up.
  const Eigen::Vector3d p = c.ToPixel({1, 3, 1}, 200, 100);
  EXPECT_NEAR(p.x(), 100 + 25, 1e-9);
  EXPECT_NEAR(p.y(), 50 - 25, 1e-9);
  EXPECT_NEAR(p.z(), 13, 1e-9);
  EXPECT_NEAR(c.PixelsPerUnit({5, 5, 5}, 100), 25, 1e-12);
}

TEST(Camera, PerspectiveProjectionByHand) {
  Camera c;
  c.projection = Projection::kPerspective;
  c.eye = {0, 0, 10};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.vertical_fov_deg = 90.0;  // tan(45 deg) = 1: at depth 10 the view is 20 tall
  c.near = 1;
  c.far = 100;
  const Eigen::Vector3d p = c.ToPixel({5, 5, 0}, 100, 100);
  EXPECT_NEAR(p.x(), 75, 1e-9);
  EXPECT_NEAR(p.y(), 25, 1e-9);
  EXPECT_NEAR(c.PixelsPerUnit({0, 0, 0}, 100), 5, 1e-12);
}

}  // namespace
}  // namespace nudge::render

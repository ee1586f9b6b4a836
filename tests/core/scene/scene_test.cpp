#include "core/scene/scene.h"

#include <gtest/gtest.h>

namespace nudge {
namespace {

TriangleMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                          (i & 4) ? hi.z() : lo.z()});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

Scene TwoPartScene() {
  Scene s;
  s.robot.mesh = Box({-1, -1, -1}, {1, 1, 1});  // radius sqrt(3) about its origin
  s.robot.start.position = {0, 0, -10};
  s.robot.goal.position = {0, 0, 10};
  Part plate;
  plate.name = "plate";
  plate.mesh = Box({-5, -5, -0.5}, {5, 5, 0.5});
  Part tab;
  tab.name = "tab";
  tab.mesh = Box({0, 0, 0}, {1, 1, 1});
  tab.pose.position = {20, 0, 0};
  tab.pose.rotation = RotationFromRpyDeg(0, 0, 90);  // x -> y: occupies x in [19, 20]
  tab.play = 1.5;
  s.parts = {plate, tab};
  return s;
}

TEST(Scene, ActivePartsAndLookup) {
  const Scene s = TwoPartScene();
  EXPECT_EQ(s.ActivePartIndices(), (std::vector<std::size_t>{1}));
  EXPECT_EQ(s.FindPart("tab"), 1);
  EXPECT_EQ(s.FindPart("nothing"), -1);
}

TEST(Scene, PartWorldBoundsApplyThePose) {
  const Aabb box = TwoPartScene().parts[1].WorldBounds();
  EXPECT_NEAR(box.min.x(), 19, 1e-12);
  EXPECT_NEAR(box.max.x(), 20, 1e-12);
  EXPECT_NEAR(box.min.y(), 0, 1e-12);
  EXPECT_NEAR(box.max.y(), 1, 1e-12);
}

TEST(Scene, DefaultBoundsAreTheSceneBoxEnlargedByTheRobotRadius) {
  const Scene s = TwoPartScene();
  const Bounds b = DefaultBounds(s);
  const double r = std::sqrt(3.0);
  // Scene box: x from -5 (plate) to 20 (tab), y -5..5, z from -11 (robot at start) to 11.
  EXPECT_NEAR(b.min.x(), -5 - r, 1e-12);
  EXPECT_NEAR(b.max.x(), 20 + r, 1e-12);
  EXPECT_NEAR(b.min.y(), -5 - r, 1e-12);
  EXPECT_NEAR(b.max.y(), 5 + r, 1e-12);
  EXPECT_NEAR(b.min.z(), -11 - r, 1e-12);
  EXPECT_NEAR(b.max.z(), 11 + r, 1e-12);
  EXPECT_FALSE(b.from_file);
}

}  // namespace
}  // namespace nudge

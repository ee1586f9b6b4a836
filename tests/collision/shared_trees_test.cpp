// Parts whose meshes are equal share one collision tree (collision/scene_geometry.h,
// PartTrees): one file placed many times is built once, and every placement still
// collides as its own part.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "collision/make_checker.h"
#include "collision/scene_geometry.h"
#include "tests/collision/test_scenes.h"

namespace nudge::collision {
namespace {

namespace t = testing;

TEST(SharedTrees, EqualMeshesAreBuiltOnce) {
  const TriangleMesh cube = t::BoxMesh(Eigen::Vector3d(0.5, 0.5, 0.5));
  TriangleMesh moved = cube;
  moved.vertices[0].x() += 1e-9;  // one coordinate apart: a mesh of its own
  std::vector<Part> parts;
  for (int i = 0; i < 5; ++i) parts.push_back(t::MakePart("bolt" + std::to_string(i), cube, t::At(3.0 * i, 0, 0)));
  parts.push_back(t::MakePart("odd", moved, t::At(0, 3, 0)));
  const Scene scene = t::MakeScene(cube, parts);
  const SceneGeometry geometry(scene);
  ASSERT_EQ(geometry.parts.size(), 6u);
  EXPECT_EQ(geometry.parts.DistinctCount(), 2u);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_EQ(&geometry.parts[i], &geometry.parts[0]) << i;
  EXPECT_NE(&geometry.parts[5], &geometry.parts[0]);

  // Each placement is its own part: the robot at bolt3 touches bolt3 alone.
  const auto checker = MakeChecker(scene, Backend::kBullet);
  Configuration c;
  c.robot.position = Eigen::Vector3d(9.5, 0, 0);
  const ContactSet contacts = checker->Contacts(c);
  EXPECT_EQ(contacts.passive, std::vector<std::size_t>{3});
  EXPECT_TRUE(contacts.active.empty());
}

}  // namespace
}  // namespace nudge::collision

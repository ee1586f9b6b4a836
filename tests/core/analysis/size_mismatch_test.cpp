// The warning for a robot and parts of very different sizes (core/analysis/size_mismatch.h).

#include "core/analysis/size_mismatch.h"

#include <gtest/gtest.h>

#include "tests/core/box_scenes.h"

namespace nudge {
namespace size_mismatch_test {

TEST(SizeMismatch, SilentWithinAHundredTimesAndSaysAUnitSlipBeyond) {
  Scene scene = testing::TabScene();  // robot 3.5 across, parts 3 and 10.4
  EXPECT_EQ(SizeMismatchWarning(scene), "");
  for (Eigen::Vector3d& v : scene.robot.mesh.vertices) v *= 1e-3;  // a mesh in metres in a mm scene
  const std::string warning = SizeMismatchWarning(scene);
  EXPECT_EQ(warning.rfind("the robot robot is ", 0), 0u) << warning;
  EXPECT_NE(warning.find(" times smaller than the parts (robot size 0.00346 mm, a typical part 10.4 mm)"), std::string::npos)
      << warning;
  EXPECT_NE(warning.find("unit slip"), std::string::npos) << warning;
  for (Eigen::Vector3d& v : scene.robot.mesh.vertices) v *= 1e6;  // now 1000 times too large
  EXPECT_NE(SizeMismatchWarning(scene).find("times larger"), std::string::npos);
  scene.parts.clear();
  EXPECT_EQ(SizeMismatchWarning(scene), "") << "nothing to compare with";
}

}  // namespace size_mismatch_test
}  // namespace nudge

// OMPL SE3 path files: the layout of printAsMatrix, a round trip bit for bit, and the
// messages for malformed lines.

#include "core/path/ompl_path.h"

#include <sstream>

#include <gtest/gtest.h>

#include "core/util/input_error.h"

namespace nudge {
namespace {

std::string MessageOf(const std::string& text) {
  std::istringstream in(text);
  try {
    ReadOmplPath(in, "p.path");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OmplPath, LayoutIsPositionThenQuaternionXyzw) {
  Configuration c;
  c.robot.position = Eigen::Vector3d(1, -2, 0.5);
  c.robot.rotation = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);  // w x y z
  c.offsets = {Eigen::Vector3d(7, 7, 7)};                      // not in an SE3 path
  EXPECT_EQ(OmplPathText({c, c}), "1 -2 0.5 0.5 -0.5 0.5 0.5 \n1 -2 0.5 0.5 -0.5 0.5 0.5 \n\n");
}

TEST(OmplPath, RoundTripIsExact) {
  Path path(3);
  for (int i = 0; i < 3; ++i) {
    path[i].robot.position = Eigen::Vector3d(0.1 * i, 1.0 / 3.0, -7e-5 * i);
    path[i].robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7 * i + 0.1, Eigen::Vector3d(1, 2, 3).normalized()));
  }
  std::istringstream in(OmplPathText(path));
  const std::vector<Pose> poses = ReadOmplPath(in, "p.path");
  ASSERT_EQ(poses.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(poses[i].position, path[i].robot.position);
    EXPECT_EQ(poses[i].rotation.coeffs(), path[i].robot.rotation.coeffs());
  }
}

TEST(OmplPath, SixDigitsAreNormalisedAndBadLinesNamed) {
  std::istringstream in("0 0 0 0 0 0.707107 0.707107 \n\n");  // printAsMatrix's default precision
  const std::vector<Pose> poses = ReadOmplPath(in, "p.path");
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_NEAR(poses[0].rotation.norm(), 1.0, 1e-15);
  EXPECT_NE(MessageOf("0 0 0 0 0 0 1\n1 2 3\n").find("p.path:2"), std::string::npos) << MessageOf("0 0 0 0 0 0 1\n1 2 3\n");
  EXPECT_NE(MessageOf("1 2 3 0 0 0 1\n1 2 x 0 0 0 1\n").find("\"x\""), std::string::npos);
  EXPECT_NE(MessageOf("1 2 3 0 0 0 0\n").find("zero"), std::string::npos);
  EXPECT_NE(MessageOf("\n\n").find("no state"), std::string::npos);
}

}  // namespace
}  // namespace nudge

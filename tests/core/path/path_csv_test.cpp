// path.csv: what WritePathCsv writes reads back bit for bit; the header names the parts;
// malformed files give errors naming the line and column.

#include "core/path/path_csv.h"

#include <numbers>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/util/input_error.h"

namespace nudge {
namespace {

using V = Eigen::Vector3d;

Path RandomPath(std::size_t configurations, std::size_t parts, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 10.0);
  Path path;
  for (std::size_t j = 0; j < configurations; ++j) {
    Configuration c;
    c.robot.position = V(n(rng), n(rng), n(rng));
    c.robot.rotation = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    for (std::size_t p = 0; p < parts; ++p) c.offsets.emplace_back(n(rng) * 1e-3, n(rng), -0.0);
    path.push_back(c);
  }
  return path;
}

TEST(PathCsv, HeaderAndRows) {
  Configuration c;
  c.robot.position = V(0.5, 0, 110);
  c.offsets = {V(0, 0, 0), V(1.5, 0, -0.25)};
  const std::string text = PathCsv({c}, {"screw-A", "screw-B"});
  EXPECT_EQ(text,
            "index,x,y,z,qw,qx,qy,qz,angle_deg,axis_x,axis_y,axis_z,screw-A.dx,screw-A.dy,screw-A.dz,screw-B.dx,"
            "screw-B.dy,screw-B.dz\n"
            "0,0.5,0,110,1,0,0,0,0,0,0,1,0,0,0,1.5,0,-0.25\n");
}

// Issue 22: the rotation also as degrees about an axis, for reading by eye.
TEST(PathCsv, RotationAsDegreesAboutAnAxis) {
  Configuration c;
  c.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, V::UnitZ()));
  Configuration d;  // -q is the same turn: written as 120 degrees, never 240
  d.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(2 * std::numbers::pi / 3, V(0, -1, 0)));
  d.robot.rotation.coeffs() *= -1.0;
  const std::string text = PathCsv({c, d}, {});
  EXPECT_NE(text.find(",90,0,0,1\n"), std::string::npos) << text;
  EXPECT_NE(text.find(",120,0,-1,0\n"), std::string::npos) << text;
}

TEST(PathCsv, ReadsTheOlderLayoutWithoutAngles) {
  std::istringstream in("index,x,y,z,qw,qx,qy,qz,a.dx,a.dy,a.dz\n0,1,2,3,0,0,0,1,0.5,0,0\n");
  const PathTable table = ReadPathCsv(in);
  ASSERT_EQ(table.part_names, std::vector<std::string>{"a"});
  ASSERT_EQ(table.path.size(), 1u);
  EXPECT_EQ(table.path[0].robot.position, V(1, 2, 3));
  EXPECT_EQ(table.path[0].robot.rotation.z(), 1.0);
  EXPECT_EQ(table.path[0].offsets[0], V(0.5, 0, 0));
}

TEST(PathCsv, RoundTripsBitForBit) {
  const std::vector<std::string> names = {"pin-1", "odd, \"name\"", "x"};
  const Path path = RandomPath(40, names.size(), 9);
  std::istringstream in(PathCsv(path, names));
  const PathTable table = ReadPathCsv(in);
  EXPECT_EQ(table.part_names, names);
  ASSERT_EQ(table.path.size(), path.size());
  for (std::size_t j = 0; j < path.size(); ++j) {
    EXPECT_EQ(table.path[j].robot.position, path[j].robot.position) << j;
    EXPECT_EQ(table.path[j].robot.rotation.coeffs(), path[j].robot.rotation.coeffs()) << j;
    EXPECT_EQ(table.path[j].offsets, path[j].offsets) << j;
  }
}

TEST(PathCsv, NoPartsAndNoRows) {
  std::istringstream in(PathCsv({}, {}));
  const PathTable table = ReadPathCsv(in);
  EXPECT_TRUE(table.part_names.empty());
  EXPECT_TRUE(table.path.empty());
}

std::string ErrorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    ReadPathCsv(in, "p.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PathCsv, MalformedFilesNameLineAndColumn) {
  const std::string header = "index,x,y,z,qw,qx,qy,qz,a.dx,a.dy,a.dz\n";
  EXPECT_EQ(ErrorOf(""), "p.csv: empty file; expected a header line");
  EXPECT_EQ(ErrorOf("index,x,y\n"), "p.csv:1: expected a header of 8 + 3 per part columns, got 3");
  EXPECT_EQ(ErrorOf("index,x,y,z,qw,qx,qy,qz,angle_deg,axis_x,axis_y,ax_z\n"),
            "p.csv:1: column 12: expected \"axis_z\", got \"ax_z\"");
  EXPECT_EQ(ErrorOf("index,x,y,z,qw,qx,qy,qz,a.dx,a.dy,b.dz\n"),
            "p.csv:1: column 11: expected \"a.dz\", got \"b.dz\"");
  EXPECT_EQ(ErrorOf(header + "0,1,2,3,1,0,0,0,0,0\n"), "p.csv:2: expected 11 fields, got 10");
  EXPECT_EQ(ErrorOf(header + "0,1,2,3,1,0,0,0,0,zero,0\n"),
            "p.csv:2: a.dy: expected a finite number, got \"zero\"");
  EXPECT_EQ(ErrorOf(header + "1,1,2,3,1,0,0,0,0,0,0\n"), "p.csv:2: index: expected 0, got \"1\"");
  EXPECT_EQ(ErrorOf(header + "0,1,2,3,0,0,0,0,0,0,0\n"), "p.csv:2: qw: zero quaternion");
}

}  // namespace
}  // namespace nudge

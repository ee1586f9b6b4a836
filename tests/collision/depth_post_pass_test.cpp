// The penetration-depth post-pass on the bundled scenes (collision/depth_post_pass.h with
// core/analysis/penetration_analysis.h): along each README's witness path, sampled at the planner's
// default resolution, lower <= upper <= used displacement <= play for every active part
// at every sample; at each README binding pose the depth is the README's `needed there`
// (hand-derived: the part must move that much along the escape direction and less in any
// direction leaves it touching), exactly; parts that need not move have depth 0; convex
// robot and part give a closed bracket. The pass's time per configuration is printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "collision/convex_decomposition.h"
#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/analysis/penetration_analysis.h"
#include "core/plan/planner.h"
#include "core/scene/scene.h"
#include "core/scene/scene_file.h"

namespace nudge::collision {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

const std::vector<std::string> kScenes = {"fig1-screws", "slot-tab",      "pins-1",   "pins-2",
                                          "pins-4",      "pins-8",        "rotate-slot", "channel-bends",
                                          "key-turn",    "decoys-16",     "bugtrap-flap"};

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

using Row = std::vector<std::string>;

std::vector<Row> Table(const std::string& text, const std::string& header) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line == header) break;
  if (!in) return rows;
  std::getline(in, line);  // | --- |
  while (std::getline(in, line) && !line.empty() && line[0] == '|') {
    Row cells;
    std::string cell;
    std::istringstream cs(line.substr(1));
    while (std::getline(cs, cell, '|')) cells.push_back(Trim(cell));
    rows.push_back(cells);
  }
  return rows;
}

Vector3d Vec(const std::string& text) {
  Vector3d v;
  std::istringstream in(text);
  char comma;
  in >> v.x() >> comma >> v.y() >> comma >> v.z();
  return v;
}

Eigen::Quaterniond Rpy(const Vector3d& deg) {
  const Vector3d r = deg * std::numbers::pi / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(r.y(), Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r.x(), Vector3d::UnitX()));
}

struct Witness {
  Path path;
  struct Binding {
    std::string part;
    Configuration c;
    Vector3d direction;
    double needed = 0.0;
  };
  std::vector<Binding> bindings;
  std::map<std::string, bool> must_move;
};

Witness ReadWitness(const Scene& scene, const fs::path& readme) {
  const std::string text = ReadText(readme);
  Witness w;
  std::map<std::string, Vector3d> offsets;
  for (const Row& row : Table(text, "| part | witness offset (mm) |")) offsets[row[0]] = Vec(row[1]);
  for (const Row& row : Table(text, "| part | must move | minimal play (mm) | play (mm) |"))
    w.must_move[row[0]] = row[1] == "yes";
  std::vector<Vector3d> slot_offsets;
  for (const std::size_t i : scene.ActivePartIndices()) slot_offsets.push_back(offsets.at(scene.parts[i].name));
  for (const Row& row : Table(text, "| step | robot position (mm) | robot rpy (deg) |")) {
    Configuration c;
    c.robot.position = Vec(row[1]);
    c.robot.rotation = Rpy(Vec(row[2]));
    c.offsets = slot_offsets;
    w.path.push_back(c);
  }
  for (const Row& row :
       Table(text, "| part | binding robot position (mm) | binding robot rpy (deg) | escape direction | "
                   "needed there (mm) |")) {
    Witness::Binding b;
    b.part = row[0];
    b.c.robot.position = Vec(row[1]);
    b.c.robot.rotation = Rpy(Vec(row[2]));
    b.c.offsets = slot_offsets;
    b.direction = Vec(row[3]).normalized();
    b.needed = std::stod(row[4]);
    w.bindings.push_back(b);
  }
  return w;
}

class BundledScenePostPass : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledScenePostPass, DepthIsBoundedByTheUsedDisplacementAndMatchesTheReadme) {
  const fs::path dir = fs::path(NUDGE_SOURCE_DIR) / "models" / GetParam();
  const Scene scene = LoadSceneFile(dir / "scene.yaml");
  const Witness witness = ReadWitness(scene, dir / "README.md");
  ASSERT_GE(witness.path.size(), 2u);
  ASSERT_FALSE(witness.bindings.empty());
  const auto checker = MakeBulletChecker(scene);
  const auto analyser = MakePenetrationAnalyser(scene, *checker);
  const double resolution = DefaultResolution(scene);
  const double tolerance = 4.0 * checker->ContactTolerance();

  // At the binding poses: the hand-derived depth, exactly, along the README's direction.
  for (const Witness::Binding& b : witness.bindings) {
    SCOPED_TRACE(b.part);
    const int index = scene.FindPart(b.part);
    ASSERT_GE(index, 0);
    const PartDepth d = analyser->Depth(b.c, static_cast<std::size_t>(index));
    // The README gives 6 decimals, as do the meshes, which assimp reads in single
    // precision; the exact-to-1e-9 checks against the meshes' own numbers are below.
    EXPECT_EQ(d.lower, d.upper);
    EXPECT_NEAR(d.lower, b.needed, 1e-6 * b.needed);
    EXPECT_NEAR((d.escape_direction - b.direction).norm(), 0.0, 1e-9);
    EXPECT_TRUE(d.confirmed);
    EXPECT_FALSE(d.upper_from_checker);
  }

  const PathPenetration pass =
      AnalysePathPenetration(*analyser, scene, witness.path, scene.planner.interpolation, resolution, tolerance);
  ASSERT_EQ(pass.parts.size(), scene.ActivePartIndices().size());
  std::printf("[ post-pass ] %s: %zu configurations at resolution %.3g in %.4f s: %.1f us per configuration\n",
              GetParam().c_str(), pass.samples, resolution, pass.time_s, 1e6 * pass.time_s / pass.samples);
  for (const PartPenetration& p : pass.parts) {
    SCOPED_TRACE(p.name);
    std::printf("[ post-pass ]   %s: depth [%.9g, %.9g] at segment %zu t %.4f, used %.6g, play %.6g, "
                "exact %d, EPA runs %zu (unreliable %zu, raw depth corrected %zu, still wrong %zu)\n",
                p.name.c_str(), p.max_lower, p.max_upper, p.at_path_index, p.at_fraction, p.used_displacement,
                p.play, p.exact, p.epa_runs, p.epa_unreliable, p.epa_corrected, p.epa_still_wrong);
    EXPECT_EQ(p.samples_exceeding_used, 0u);
    EXPECT_LE(p.max_lower, p.max_upper);
    EXPECT_LE(p.max_upper, p.used_displacement + tolerance) << "PD <= used displacement";
    EXPECT_LE(p.used_displacement, p.play) << "used displacement <= play";
    EXPECT_TRUE(p.confirmed);
    EXPECT_FALSE(p.upper_from_checker);
    EXPECT_EQ(p.uncertified_pairs, 0u);
    if (witness.must_move.at(p.name)) {
      double needed = 0.0;
      for (const Witness::Binding& b : witness.bindings)
        if (b.part == p.name) needed = b.needed;
      // The sampled maximum reaches the binding depth to within the sampling step.
      EXPECT_GE(p.max_lower, needed - resolution);
      EXPECT_GT(p.samples_penetrating, 0u);
    } else {
      EXPECT_EQ(p.max_upper, 0.0) << "a part that need not move is not penetrated";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, BundledScenePostPass, ::testing::ValuesIn(kScenes),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(DepthPostPass, ConvexRobotAndConvexPartGiveAClosedBracket) {
  const fs::path dir = fs::path(NUDGE_SOURCE_DIR) / "models" / "slot-tab";
  const Scene scene = LoadSceneFile(dir / "scene.yaml");
  const auto checker = MakeBulletChecker(scene);
  const auto analyser = MakePenetrationAnalyser(scene, *checker);
  const std::size_t tab = static_cast<std::size_t>(scene.FindPart("tab"));
  ASSERT_EQ(DecomposeConvex(scene.parts[tab].mesh).pieces.size(), 1u);
  ASSERT_EQ(DecomposeConvex(scene.robot.mesh).pieces.size(), 1u);
  // The peg (x in [-10, 10] about its centre) with its centre at x = -1 - s overlaps the
  // tab (x in [8, 10.5]) by 1 - s along x; every other direction needs more than 20.
  Configuration c;
  c.offsets.assign(scene.ActivePartIndices().size(), Vector3d::Zero());
  for (const double s : {0.0, 0.25, 0.5}) {
    c.robot.position = Vector3d(-1.0 - s, 0.0, 0.0);
    const PartDepth d = analyser->Depth(c, tab);
    EXPECT_NEAR(d.lower, 1.0 - s, 1e-12) << s;  // the peg's +x face at 9 - s, the tab from 8
    EXPECT_EQ(d.lower, d.upper);
  }
}

TEST(DepthPostPass, NonConvexPartBracketHolds) {
  // fig1's screw-B (shaft and head: two components) against the pentagon in the channel.
  const fs::path dir = fs::path(NUDGE_SOURCE_DIR) / "models" / "fig1-screws";
  const Scene scene = LoadSceneFile(dir / "scene.yaml");
  const auto checker = MakeBulletChecker(scene);
  const auto analyser = MakePenetrationAnalyser(scene, *checker);
  const std::size_t screw = static_cast<std::size_t>(scene.FindPart("screw-B"));
  Configuration c;
  c.offsets.assign(scene.ActivePartIndices().size(), Vector3d::Zero());
  // The pentagon's +x side (x = 8.090170 in the STL, read as a float) against the shaft,
  // whose 16-gon has a vertex at x = 6.5 (the head, y > 15.5, is beyond the pentagon).
  double side = -1e300, shaft = 1e300;
  for (const Vector3d& v : scene.robot.mesh.vertices) side = std::max(side, v.x());
  for (const Vector3d& v : scene.parts[screw].mesh.vertices)
    if (v.y() < 15.0) shaft = std::min(shaft, (scene.parts[screw].pose * v).x());
  EXPECT_NEAR(side, 8.090170, 1e-6);
  EXPECT_EQ(shaft, 6.5);
  for (const double x : {-1.0, 0.0, 0.1, 0.5, 1.0}) {
    c.robot.position = Vector3d(x, 0.0, 60.0);
    const PartDepth d = analyser->Depth(c, screw);
    const double truth = side + x - shaft;
    EXPECT_NEAR(d.lower, truth, 1e-9 * truth) << x;
    EXPECT_NEAR(d.upper, truth, 1e-9 * truth) << x;
    EXPECT_TRUE(d.confirmed);
  }
}

}  // namespace
}  // namespace nudge::collision

namespace nudge::collision {
namespace {

// The jump pose (core/space/interpolation.h) is sampled as CheckMotion checks it. pins-1's block
// at the README's binding pose (-0.9, 0, 100) penetrates pin-1 by 0.6 along +x; with pin-1
// at 0.7 there it is free. The block then leaves the pin along +z in one step (40 mm at a
// resolution of 50), but pin-1 jumps back to 0 at once: the robot, still at the binding
// pose, touches it at the jump pose only. The post-pass must see that pose: depth 0.6 with
// a used displacement of 0, the bound broken.
TEST(DepthPostPass, SamplesTheJumpPoseOfATeleportedMotion) {
  const fs::path dir = fs::path(NUDGE_SOURCE_DIR) / "models" / "pins-1";
  const Scene scene = LoadSceneFile(dir / "scene.yaml");
  const auto checker = MakeBulletChecker(scene);
  const auto analyser = MakePenetrationAnalyser(scene, *checker);
  ASSERT_EQ(scene.ActivePartIndices().size(), 1u);
  Configuration a, b;
  a.robot.position = Vector3d(-0.9, 0.0, 100.0);
  a.offsets = {Vector3d(0.7, 0.0, 0.0)};
  b.robot.position = Vector3d(-0.9, 0.0, 140.0);
  b.offsets = {Vector3d::Zero()};
  const double resolution = 50.0;
  const ObstacleInterpolation mode = ObstacleInterpolation::kTeleport;
  ASSERT_FALSE(checker->InCollision(a));
  ASSERT_FALSE(checker->InCollision(b));
  const MotionCheck m = checker->CheckMotion(a, b, mode, resolution);
  ASSERT_EQ(m.steps, 1);
  ASSERT_FALSE(m.free);
  ASSERT_EQ(m.contact_fraction, 0.0) << "the contact is at the jump pose only";

  const double tolerance = 4.0 * checker->ContactTolerance();
  const PathPenetration pass = AnalysePathPenetration(*analyser, scene, {a, b}, mode, resolution, tolerance);
  EXPECT_EQ(pass.samples, 3u) << "path[0], the jump pose, t = 1";
  const PartPenetration& p = pass.parts.at(0);
  EXPECT_NEAR(p.max_lower, 0.6, 1e-6);
  EXPECT_EQ(p.samples_exceeding_used, 1u);
  EXPECT_FALSE(p.bound_holds);

  // Linear interpolation has no jump pose (one step: 40 + 0.7 < 50): path[0] and t = 1.
  const PathPenetration linear =
      AnalysePathPenetration(*analyser, scene, {a, b}, ObstacleInterpolation::kLinear, resolution, tolerance);
  EXPECT_EQ(linear.samples, 2u);
  EXPECT_EQ(linear.parts.at(0).samples_exceeding_used, 0u);
}

}  // namespace
}  // namespace nudge::collision

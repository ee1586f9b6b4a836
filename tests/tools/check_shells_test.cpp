// `nudge check` on meshes of several shells (issue 18): a part written as three touching
// boxes (tests/data/meshes/touching_boxes.stl) is three solids, so a robot wholly inside
// any of them touches it, with both backends; a closed box with an open sheet across it
// (box_and_sheet.stl) is one solid and one surface. The executable itself is run.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/tools/nudge_process.h"

namespace nudge::test {
namespace {

const fs::path kShellMeshes = fs::path(NUDGE_TEST_DATA_DIR) / "meshes";

/// A scene of a probe (the L of boxes scaled by 0.1: 0.2 x 0.2 x 0.1 from its origin) and
/// one passive part made of `part_mesh`.
fs::path ShellScene(const fs::path& dir, const std::string& part_mesh, const std::string& start) {
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml")
      << "format: 1\nunits: mm\nrobot:\n  name: probe\n  mesh: "
      << (kShellMeshes / "touching_boxes.stl").string() << "\n  scale: 0.1\n"
      << "  start: {position: " << start << "}\n  goal: {position: [4, 4, 0.45]}\n"
      << "parts:\n  - {name: wall, mesh: " << (kShellMeshes / part_mesh).string() << "}\n"
      << "bounds: {min: [-3, -3, -3], max: [5, 5, 5]}\n";
  return dir / "scene.yaml";
}

std::string Check(const fs::path& scene, const std::string& backend, int& exit_code) {
  const RunResult run = RunNudge("check " + scene.string() + " --collision " + backend,
                                 FreshScratch("check_shells"));
  EXPECT_TRUE(run.exited) << run.Describe();
  exit_code = run.exit_code;
  return run.out + run.err;
}

TEST(CheckShells, ARobotInsideOneOfTouchingBoxesTouchesThePart) {
  const fs::path dir = FreshScratch("check_shells_scenes");
  for (const std::string backend : {"bullet", "fcl"}) {
    // Inside a (the box the others share faces with), b and c, 0.3 or more from every face.
    for (const std::string start : {"[0.4, 0.4, 0.45]", "[1.4, 0.4, 0.45]", "[0.4, 1.4, 0.45]"}) {
      int code = -1;
      const std::string out = Check(ShellScene(dir / "inside", "touching_boxes.stl", start), backend, code);
      EXPECT_EQ(code, 3) << backend << " " << start << "\n" << out;
      EXPECT_NE(out.find("start pose: the robot touches passive part \"wall\""), std::string::npos)
          << backend << " " << start << "\n" << out;
    }
    // In the notch of the L, clear of all three.
    int code = -1;
    const std::string out = Check(ShellScene(dir / "notch", "touching_boxes.stl", "[1.4, 1.4, 0.45]"), backend, code);
    EXPECT_EQ(code, 0) << backend << "\n" << out;
    EXPECT_NE(out.find("start: free"), std::string::npos) << out;
    EXPECT_NE(out.find("meshes: all closed (solids: a body wholly inside another touches it); "
                       "probe: 3 closed shells, each a solid; wall: 3 closed shells, each a solid"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("4 reversed duplicates merged"), std::string::npos) << out;
  }
}

TEST(CheckShells, AClosedBoxKeepsItsSolidBesideAnOpenSheet) {
  const fs::path dir = FreshScratch("check_shells_scenes");
  for (const std::string backend : {"bullet", "fcl"}) {
    int code = -1;
    // Inside the box, under the sheet (z = 0.5) and clear of it.
    const std::string inside = Check(ShellScene(dir / "box", "box_and_sheet.stl", "[0.4, 0.4, 0.2]"), backend, code);
    EXPECT_EQ(code, 3) << backend << "\n" << inside;
    EXPECT_NE(inside.find("start pose: the robot touches passive part \"wall\""), std::string::npos) << inside;
    EXPECT_NE(inside.find("open meshes (surface contact only, a body inside them is not detected): "
                          "wall (1 of 2 shells open, 4 boundary edges; its 1 closed shell is a solid)"),
              std::string::npos)
        << inside;
    EXPECT_NE(inside.find("probe: 3 closed shells, each a solid"), std::string::npos) << inside;
    // Under the sheet only: a surface holds nothing.
    const std::string under = Check(ShellScene(dir / "sheet", "box_and_sheet.stl", "[1.4, 0.4, 0.2]"), backend, code);
    EXPECT_EQ(code, 0) << backend << "\n" << under;
    EXPECT_NE(under.find("start: free"), std::string::npos) << under;
  }
}

}  // namespace
}  // namespace nudge::test

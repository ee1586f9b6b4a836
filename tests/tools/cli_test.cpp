// End-to-end tests of the `nudge` executable: what a user types and sees.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

Outcome RunNudge(const std::string& args) {
  const nudge::test::RunResult run = nudge::test::RunNudge(args, nudge::test::FreshScratch("cli"));
  return {run.exit_code, run.out + run.err};
}

std::string Models() { return std::string(NUDGE_SOURCE_DIR) + "/models"; }

TEST(Cli, VersionAndHelp) {
  const Outcome version = RunNudge("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("nudge " NUDGE_VERSION), std::string::npos) << version.out;
  const Outcome help = RunNudge("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("check"), std::string::npos);
  EXPECT_NE(help.out.find("Exit codes"), std::string::npos);
  const Outcome check_help = RunNudge("check --help");
  EXPECT_EQ(check_help.exit_code, 0);
  EXPECT_NE(check_help.out.find("--active"), std::string::npos);
}

TEST(Cli, BadCommandLineExitsTwo) {
  EXPECT_EQ(RunNudge("").exit_code, 2);
  EXPECT_EQ(RunNudge("frobnicate").exit_code, 2);
  EXPECT_EQ(RunNudge("check").exit_code, 2);
  const Outcome bad_active = RunNudge("check " + Models() + "/slot-tab/scene.yaml --active tab");
  EXPECT_EQ(bad_active.exit_code, 2);
  EXPECT_NE(bad_active.out.find("--active: expected NAME:PLAY"), std::string::npos) << bad_active.out;
  const Outcome unknown_part =
      RunNudge("check " + Models() + "/slot-tab/scene.yaml --active nosuchpart:1");
  EXPECT_EQ(unknown_part.exit_code, 2);
  EXPECT_NE(unknown_part.out.find("no part named \"nosuchpart\""), std::string::npos)
      << unknown_part.out;
}

TEST(Cli, BadSceneGivesOneLineNamingFileLineAndKey) {
  const fs::path dir = fs::temp_directory_path() / "nudge_cli_test_bad_scene";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << "format: 1\nunits: furlongs\n";
  const Outcome run = RunNudge("check " + scene.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.out.find(scene.string() + ":2: units:"), std::string::npos) << run.out;
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  const Outcome missing = RunNudge("check " + (dir / "absent.yaml").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("absent.yaml"), std::string::npos) << missing.out;
  fs::remove_all(dir);
}

TEST(Cli, CheckDescribesEveryBundledScene) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(Models())) {
    const fs::path scene = entry.path() / "scene.yaml";
    if (!fs::exists(scene)) continue;
    ++scenes;
    const Outcome run = RunNudge("check " + scene.string());
    EXPECT_EQ(run.exit_code, 0) << scene << "\n" << run.out;
    for (const char* word : {"units: mm", "robot ", "bounding radius", "parts:", "active",
                             "bounds of the robot's reference point", "start", "goal"})
      EXPECT_NE(run.out.find(word), std::string::npos) << scene << " lacks '" << word << "'\n"
                                                       << run.out;
  }
  EXPECT_GE(scenes, 7) << "fig1-screws, slot-tab, pins-1/2/4/8 and a rotation scene";
}

TEST(Cli, ActiveOverrideMakesAPartActive) {
  const std::string scene = Models() + "/slot-tab/scene.yaml";
  const Outcome run = RunNudge("check " + scene + " --active tab:0");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("(0 active)"), std::string::npos) << run.out;
}

// slot-tab with the robot's start moved; the meshes are the bundled ones.
fs::path SlotTabWithStart(const std::string& position, const std::string& folder) {
  const fs::path dir = fs::temp_directory_path() / folder;
  fs::create_directories(dir);
  const std::string meshes = Models() + "/slot-tab/meshes/";
  std::ofstream(dir / "scene.yaml")
      << "format: 1\nunits: mm\nrobot:\n  name: peg\n  mesh: " << meshes << "peg.stl\n"
      << "  start: {position: " << position << "}\n  goal: {position: [0, 0, 60]}\n"
      << "parts:\n  - {name: plate, mesh: " << meshes << "plate.stl}\n"
      << "  - {name: tab, mesh: " << meshes << "tab.stl, play: 3}\n"
      << "bounds: {min: [-15, -15, -70], max: [15, 15, 70]}\n";
  return dir / "scene.yaml";
}

TEST(Cli, CheckSaysStartAndGoalAreFree) {
  const Outcome run = RunNudge("check " + Models() + "/slot-tab/scene.yaml");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("start: free"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("goal: free"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("meshes: all closed"), std::string::npos) << run.out;
}

TEST(Cli, StartTouchingAPassivePartExitsThreeNamingIt) {
  // The peg at x = 5 crosses the hole's +x edge (hole half-width 10.5, peg 10).
  const fs::path scene = SlotTabWithStart("[5, 0, -30]", "nudge_cli_test_passive_start");
  const Outcome run = RunNudge("check " + scene.string());
  EXPECT_EQ(run.exit_code, 3) << run.out;
  EXPECT_NE(run.out.find("start pose: the robot touches passive part \"plate\""),
            std::string::npos)
      << run.out;
  fs::remove_all(scene.parent_path());
}

TEST(Cli, StartTouchingAnActivePartIsClearedWithinItsPlayOnly) {
  // Centred in the hole the peg overlaps the tab by 2 mm: play 3 clears it, play 1 cannot.
  const fs::path scene = SlotTabWithStart("[0, 0, 0]", "nudge_cli_test_active_start");
  const Outcome cleared = RunNudge("check " + scene.string());
  EXPECT_EQ(cleared.exit_code, 0) << cleared.out;
  EXPECT_NE(cleared.out.find("start: touches active part tab; displacing it by"),
            std::string::npos)
      << cleared.out;
  const Outcome blocked = RunNudge("check " + scene.string() + " --active tab:1");
  EXPECT_EQ(blocked.exit_code, 3) << blocked.out;
  EXPECT_NE(blocked.out.find("touches active part \"tab\" and no displacement within its "
                             "play 1 was found to clear it"),
            std::string::npos)
      << blocked.out;
  fs::remove_all(scene.parent_path());
}

TEST(Cli, CheckReportsOpenMeshesAndTakesTheFclBackend) {
  const fs::path cfg = fs::path(NUDGE_OMPLAPP_DIR) / "Twistycool.cfg";
  if (!fs::exists(cfg)) GTEST_SKIP() << "OMPL.app problems not found at " << NUDGE_OMPLAPP_DIR;
  const Outcome run = RunNudge("check " + cfg.string() + " --collision fcl");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("open meshes (surface contact only"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("world ("), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(fcl collision checks)"), std::string::npos) << run.out;
  EXPECT_EQ(RunNudge("check " + cfg.string() + " --collision ode").exit_code, 2);
}

TEST(Cli, CheckReadsOmplAppProblems) {
  const fs::path cfg = fs::path(NUDGE_OMPLAPP_DIR) / "alpha-1.5.cfg";
  if (!fs::exists(cfg)) GTEST_SKIP() << "OMPL.app problems not found at " << NUDGE_OMPLAPP_DIR;
  const Outcome run = RunNudge("check " + cfg.string() + " --active world:2.5");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("units: unspecified"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("world"), std::string::npos);
  EXPECT_NE(run.out.find("(1 active)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("1008 triangles (2016 triangles in the file"), std::string::npos) << run.out;
}

}  // namespace

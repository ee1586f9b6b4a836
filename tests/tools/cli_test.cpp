// End-to-end tests of the `nudge` executable: what a user types and sees.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

Outcome RunNudge(const std::string& args) {
  const std::string command =
      std::string(NUDGE_BINARY_DIR) + "/tools/nudge " + args + " 2>&1";
  Outcome run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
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

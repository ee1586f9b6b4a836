// The bundled STEP assembly (models/gearbox): its generator and `nudge import` reproduce the
// committed files byte for byte; the README's witness path is free (FCL judge) on the meshes
// nudge reads from the STEP file, and the binding pose needs exactly the stated offset;
// import then plan runs end to end; `nudge import` refuses bad input with exit 2.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/path/path_csv.h"
#include "core/scene/scene_file.h"
#include "tests/core/file_text.h"
#include "tests/support/fcl_path_judge.h"
#include "tests/tools/judged_report.h"
#include "tests/tools/nudge_process.h"
#include "tools/bench/gearbox_model.h"
#include "tools/step/step_assembly_writer.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;
using test::FreshScratch;
using test::ModelsDir;
using test::ReadFileText;
using test::RunNudgeArgs;

fs::path GearboxDir() { return ModelsDir() / "gearbox"; }
fs::path GearboxStep() { return GearboxDir() / "gearbox.step"; }

// The committed file was written by another process (`nudge-bench gearbox-step`), at other
// memory addresses: OCCT's writer orders the colours by address unless tools/step fixes
// the order, so this also tests that two runs give the same bytes with colours.
TEST(GearboxModel, GeneratorWritesTheCommittedStepFileByteForByte) {
  const fs::path dir = FreshScratch("gearbox_generator");
  step::WriteStepAssembly(bench::GearboxAssembly(), dir / "gearbox.step");
  EXPECT_TRUE(ReadFileText(dir / "gearbox.step") == ReadFileText(GearboxStep()))
      << "regenerate with: nudge-bench gearbox-step models/gearbox/gearbox.step";
  fs::remove_all(dir);
}

TEST(GearboxModel, ImportWritesTheCommittedScene) {
  const fs::path dir = FreshScratch("gearbox_import");
  const test::RunResult run =
      RunNudgeArgs({"import", GearboxStep().string(), "-o", (dir / "out").string(), "--robot", "cover", "--frame",
                    "housing"},
                   dir);
  ASSERT_TRUE(run.exited && run.exit_code == 0) << run.Describe() << run.out << run.err;
  std::string written = ReadFileText(dir / "out" / "scene.yaml");
  // The one difference: the path to the STEP file from the folder written.
  const std::string path =
      "\"" + fs::relative(fs::absolute(GearboxStep()), fs::absolute(dir / "out")).generic_string() + "\"";
  for (std::size_t at; (at = written.find(path)) != std::string::npos;) written.replace(at, path.size(), "\"gearbox.step\"");
  EXPECT_EQ(written, ReadFileText(GearboxDir() / "scene.yaml"))
      << "regenerate with: nudge import models/gearbox/gearbox.step -o models/gearbox --robot cover --frame housing --force";
  fs::remove_all(dir);
}

/// The committed scene as nudge reads it, through the STEP file.
const Scene& GearboxScene() {
  static const Scene scene = LoadSceneFile(GearboxDir() / "scene.yaml");
  return scene;
}

TEST(GearboxModel, EveryPartHasItsProductsColourFromTheStepFile) {
  const Scene& scene = GearboxScene();
  // tools/bench/gearbox_model.cpp's colours, read back through XDE and written by import.
  const std::map<std::string, Eigen::Vector3d> expected = {{"housing", {0.30, 0.45, 0.36}},
                                                          {"shaft", {0.78, 0.79, 0.82}},
                                                          {"bearing", {0.80, 0.62, 0.25}},
                                                          {"screw-1", {0.22, 0.22, 0.25}},
                                                          {"screw-5", {0.22, 0.22, 0.25}}};
  ASSERT_EQ(scene.parts.size(), 8u);
  for (const Part& part : scene.parts) {
    ASSERT_TRUE(part.color.has_value()) << part.name;
    const auto it = expected.find(part.name);
    if (it != expected.end()) {
      EXPECT_LT((*part.color - it->second).norm(), 1e-3) << part.name;
    }
  }
}

Configuration At(const Eigen::Vector3d& robot, const std::string& part, const Eigen::Vector3d& offset) {
  const judge::FclPathJudge judge(GearboxScene());
  Configuration c;
  c.robot.position = robot;
  for (const std::string& name : judge.ActivePartNames())
    c.offsets.push_back(name == part ? offset : Eigen::Vector3d::Zero());
  return c;
}

TEST(GearboxModel, WitnessPathIsFreeAndTheLockingScrewBindsAtTheStatedOffset) {
  const Scene& scene = GearboxScene();
  const judge::FclPathJudge judge(scene);
  std::ifstream csv(GearboxDir() / "witness.csv");
  const PathTable table = ReadPathCsv(csv, "witness.csv");
  ASSERT_EQ(table.part_names, judge.ActivePartNames());
  ASSERT_EQ(table.path.size(), 4u);
  const judge::PathVerdict verdict = judge.Judge(table.path, ObstacleInterpolation::kTeleport, 0.5);
  EXPECT_TRUE(verdict.free) << verdict.failure;

  // README: at the binding pose the locking screw needs 1.1 along +x (minimal play 1 + 0.1).
  const Eigen::Vector3d binding(-0.9, 0, 75);
  const auto free_at = [&](const Eigen::Vector3d& offset) {
    return judge.Judge({At(binding, "screw-5", offset)}, ObstacleInterpolation::kTeleport, 0.5).free;
  };
  EXPECT_TRUE(free_at(Eigen::Vector3d(1.12, 0, 0)));
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Eigen::Vector3d u = Eigen::Vector3d(x, y, z).normalized();
        EXPECT_FALSE(free_at(1.08 * u)) << "a shorter offset along " << u.transpose() << " clears the cover";
      }
}

TEST(GearboxModel, ImportThenPlanMovesOnlyTheLockingScrew) {
  const fs::path dir = FreshScratch("gearbox_plan");
  const fs::path scene = dir / "gb" / "scene.yaml";
  // --frame before the assembly: it takes one instance, and the file stays the assembly.
  const test::RunResult imported = RunNudgeArgs(
      {"import", "--frame", "housing", GearboxStep().string(), "-o", (dir / "gb").string(), "--robot", "cover"}, dir);
  ASSERT_EQ(imported.exit_code, 0) << imported.Describe() << imported.out << imported.err;
  const test::RunResult run = RunNudgeArgs(
      {"plan", scene.string(), "-o", (dir / "plan").string(), "--no-pictures", "--max-iterations", "2000"}, dir);
  ASSERT_TRUE(run.exited && run.exit_code == 0) << run.Describe() << run.out << run.err;
  const nlohmann::json report = nlohmann::json::parse(ReadFileText(dir / "plan" / "report.json"));
  for (const nlohmann::json& part : report["parts"])
    EXPECT_EQ(part["moved"].get<bool>(), part["name"] == "screw-5") << part.dump();
  const nlohmann::json& cad = report["scene"]["cad_meshes"];
  ASSERT_EQ(cad.size(), 9u);
  EXPECT_EQ(cad[0]["body"], "cover");
  EXPECT_EQ(cad[0]["product"], "cover");
  EXPECT_EQ(cad[0]["file_length_unit"], "millimetre");
  EXPECT_GT(cad[0]["linear"].get<double>(), 0.0);
  EXPECT_TRUE(test::ExpectSolvedPathJudgedFree(scene, dir / "plan"));
  fs::remove_all(dir);
}

TEST(GearboxModel, ImportRefusesBadInputWithExitTwoNamingTheProblem) {
  const fs::path dir = FreshScratch("gearbox_bad");
  std::ofstream(dir / "not.step") << "solid x\nendsolid x\n";
  test::RunResult run = RunNudgeArgs({"import", (dir / "not.step").string(), "-o", (dir / "a").string()}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find((dir / "not.step").string() + ": not a STEP file"), std::string::npos) << run.err;

  run = RunNudgeArgs({"import", GearboxStep().string(), "-o", (dir / "b").string(), "--robot", "lid"}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--robot: no instance is named \"lid\" (instances: housing, shaft, bearing, cover, screw-1"),
            std::string::npos)
      << run.err;
  run = RunNudgeArgs({"import", GearboxStep().string(), "-o", (dir / "b").string(), "--robot", "screw"}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("\"screw\" is a product placed 5 times"), std::string::npos) << run.err;

  ASSERT_EQ(RunNudgeArgs({"import", GearboxStep().string(), "-o", (dir / "c").string()}, dir).exit_code, 0);
  run = RunNudgeArgs({"import", GearboxStep().string(), "-o", (dir / "c").string()}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("exists (pass --force to overwrite it)"), std::string::npos) << run.err;
  fs::remove_all(dir);
}

// OpenCASCADE is a module that nudge opens only to read a CAD file
// (core/scene/occt_reading.h): without it, reading one is a broken installation, exit 4,
// said with where nudge looked; nothing is written.
TEST(GearboxModel, WithoutItsOpenCascadeModuleImportSaysTheInstallationIsBroken) {
  const fs::path dir = FreshScratch("gearbox_no_module");
  const fs::path missing = dir / "libnudge_occt_reading.so";
  ASSERT_EQ(setenv("NUDGE_OCCT_MODULE", missing.c_str(), 1), 0);
  const test::RunResult run = RunNudgeArgs({"import", GearboxStep().string(), "-o", (dir / "d").string()}, dir);
  unsetenv("NUDGE_OCCT_MODULE");
  EXPECT_EQ(run.exit_code, 4) << run.err;
  EXPECT_NE(run.err.find("nudge import: broken installation"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(missing.string()), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "d"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge

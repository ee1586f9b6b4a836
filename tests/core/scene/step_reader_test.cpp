// Tests of core/scene/step_reader.cpp against answers known without OCCT: boxes and
// cylinders written by tools/step's STEP writer in mm, inches and metres, read back into
// scene units (sizes, volumes, placements, product-tree names), the selector, the scene
// format's CAD mesh keys, and bad files.

#include "core/scene/step_reader.h"

#include <cctype>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/geometry/mesh_closure.h"
#include "core/scene/scene_file.h"
#include "core/util/input_error.h"
#include "tools/step/step_assembly_writer.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("nudge-step-reader-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

/// The signed volume of a closed mesh (divergence theorem).
double Volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles)
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6.0;
}

/// A 10 x 20 x 30 mm block placed twice, a pin (cylinder r 2, length 10 along z) once.
step::AssemblySpec BlocksAndPin() {
  step::AssemblySpec a;
  a.name = "fixture";
  a.products.push_back({"block", {step::Box{Vector3d(0, 0, 0), Vector3d(10, 20, 30)}}, {}, {{1.0, 0.0, 0.0}}});
  a.products.push_back({"pin", {step::Cylinder{Vector3d(0, 0, 0), Vector3d(0, 0, 1), 2.0, 10.0}}, {}, std::nullopt});
  Pose second;
  second.position = Vector3d(100, 0, 0);
  Pose pin;
  pin.position = Vector3d(0, 50, 5);
  pin.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX());
  a.instances = {{0, Pose()}, {0, second}, {1, pin}};
  return a;
}

const fs::path& FileIn(step::StepUnit unit) {
  static std::map<int, fs::path> files;
  auto [it, fresh] = files.try_emplace(static_cast<int>(unit), Scratch("fixture-" + std::to_string(static_cast<int>(unit)) + ".step"));
  if (fresh) step::WriteStepAssembly(BlocksAndPin(), it->second, unit);
  return it->second;
}

TEST(StepReader, ReadsTheProductTreeWithNamesPlacementsAndExactMillimetres) {
  const StepAssembly& a = ReadStepAssembly(FileIn(step::StepUnit::kMillimetre), Units::kMillimetre, {});
  ASSERT_EQ(a.products.size(), 2u);
  ASSERT_EQ(a.instances.size(), 3u);
  EXPECT_EQ(a.instances[0].name, "block-1");
  EXPECT_EQ(a.instances[1].name, "block-2");
  EXPECT_EQ(a.instances[2].name, "pin");
  EXPECT_EQ(a.products[a.instances[2].product].name, "pin");
  EXPECT_EQ(a.file_length_unit, "millimetre");
  const TriangleMesh& block = a.products[a.instances[0].product].mesh.mesh;
  const Aabb box = block.Bounds();
  EXPECT_LT((box.min - Vector3d(0, 0, 0)).norm(), 1e-9);
  EXPECT_LT((box.max - Vector3d(10, 20, 30)).norm(), 1e-9);
  EXPECT_NEAR(Volume(block), 6000.0, 1e-6);
  EXPECT_TRUE(AnalyseClosure(block).closed);
  EXPECT_LT((a.instances[1].placement.position - Vector3d(100, 0, 0)).norm(), 1e-9);
  EXPECT_LT((a.instances[2].placement.position - Vector3d(0, 50, 5)).norm(), 1e-9);
  EXPECT_LT(a.instances[2].placement.rotation.angularDistance(
                Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()))),
            1e-9);
  ASSERT_TRUE(a.products[0].colour.has_value());
  EXPECT_NEAR((*a.products[0].colour)[0], 1.0, 1e-6);
  EXPECT_NEAR((*a.products[0].colour)[1], 0.0, 1e-6);
}

TEST(StepReader, CylinderIsAClosedInscribedPolyhedronWithinTheDeflection) {
  const StepAssembly& a = ReadStepAssembly(FileIn(step::StepUnit::kMillimetre), Units::kMillimetre, {});
  const StepProduct& pin = a.products[1];
  EXPECT_TRUE(AnalyseClosure(pin.mesh.mesh).closed);
  const double exact = std::numbers::pi * 4.0 * 10.0;
  const double v = Volume(pin.mesh.mesh);
  EXPECT_LT(v, exact);  // inscribed: the facets cut inside the circle
  // Each chord lies at most `linear` inside the circle, so the section's area loses at
  // most its perimeter times that.
  EXPECT_GT(v, exact - 2.0 * std::numbers::pi * 2.0 * pin.linear * 10.0);
  EXPECT_NEAR(pin.linear, StepTessellation::kDefaultLinearFraction * std::sqrt(4.0 * 4.0 + 4.0 * 4.0 + 100.0), 0.01);
  EXPECT_EQ(pin.angular_deg, StepTessellation::kDefaultAngularDeg);
}

TEST(StepReader, ConvertsInchAndMetreFilesToTheSceneUnitsExactly) {
  for (const step::StepUnit unit : {step::StepUnit::kInch, step::StepUnit::kMetre}) {
    SCOPED_TRACE(static_cast<int>(unit));
    const StepAssembly& mm = ReadStepAssembly(FileIn(unit), Units::kMillimetre, {});
    std::string unit_name = mm.file_length_unit;  // OCCT: "INCH" (a conversion-based unit), "metre"
    for (char& c : unit_name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(unit_name, unit == step::StepUnit::kInch ? "inch" : "metre");
    const Aabb box = mm.products[0].mesh.mesh.Bounds();
    EXPECT_LT((box.max - Vector3d(10, 20, 30)).norm(), 1e-9);
    EXPECT_LT((mm.instances[1].placement.position - Vector3d(100, 0, 0)).norm(), 1e-9);
    const StepAssembly& inches = ReadStepAssembly(FileIn(unit), Units::kInch, {});
    const Aabb box_in = inches.products[0].mesh.mesh.Bounds();
    EXPECT_LT((box_in.max - Vector3d(10, 20, 30) / 25.4).norm(), 1e-12);
    EXPECT_LT((inches.instances[1].placement.position - Vector3d(100 / 25.4, 0, 0)).norm(), 1e-12);
    const StepAssembly& metres = ReadStepAssembly(FileIn(unit), Units::kMetre, {});
    // The file holds 13 significant digits (an inch file: 0.3937007874016 for 10 mm).
    EXPECT_NEAR(Volume(metres.products[0].mesh.mesh), 6000e-9, 6000e-9 * 1e-9);
  }
}

TEST(StepReader, SelectorPicksOneProductInItsOwnFrameAndWholeFileIsPlaced) {
  const fs::path& file = FileIn(step::StepUnit::kMillimetre);
  const StepMesh pin = LoadStepMesh(file, std::string("pin"), Units::kMillimetre, {});
  const Aabb pin_box = pin.loaded.mesh.Bounds();
  EXPECT_NEAR(pin_box.max.z(), 10.0, 1e-9);  // own frame: along z, not turned
  EXPECT_EQ(pin.source.product, std::optional<std::string>("pin"));
  // An instance name selects its product.
  EXPECT_NEAR(Volume(LoadStepMesh(file, std::string("block-2"), Units::kMillimetre, {}).loaded.mesh), 6000.0, 1e-6);
  // No selector: everything placed; the pin turned about x lies along -y from y = 50 (not
  // turned, its radius would reach y = 52).
  const Aabb all = LoadStepMesh(file, std::nullopt, Units::kMillimetre, {}).loaded.mesh.Bounds();
  EXPECT_NEAR(all.max.x(), 110.0, 1e-9);
  EXPECT_NEAR(all.max.y(), 50.0, 1e-9);
  try {
    LoadStepMesh(file, std::string("nothing"), Units::kMillimetre, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find("no product or instance is named \"nothing\" (products: block, pin)"),
              std::string::npos)
        << e.what();
  }
}

TEST(StepReader, TessellationSettingsAreUsedAndRecorded) {
  StepTessellation fine;
  fine.linear = 0.01;
  fine.angular_deg = 5.0;
  const StepMesh coarse = LoadStepMesh(FileIn(step::StepUnit::kMillimetre), std::string("pin"), Units::kMillimetre, {});
  const StepMesh dense = LoadStepMesh(FileIn(step::StepUnit::kMillimetre), std::string("pin"), Units::kMillimetre, fine);
  EXPECT_EQ(dense.source.linear, 0.01);
  EXPECT_EQ(dense.source.angular_deg, 5.0);
  EXPECT_GT(dense.loaded.mesh.TriangleCount(), coarse.loaded.mesh.TriangleCount());
  EXPECT_NEAR(Volume(dense.loaded.mesh), std::numbers::pi * 40.0, std::numbers::pi * 40.0 * 0.005);
}

TEST(StepReader, ReadsIgesThroughTheSameTreeAndConvertsItsUnit) {
  const fs::path file = Scratch("fixture.igs");
  step::WriteIgesAssembly(BlocksAndPin(), file, step::StepUnit::kInch);
  const StepMesh all = LoadStepMesh(file, std::nullopt, Units::kMillimetre, {});
  const Aabb box = all.loaded.mesh.Bounds();
  EXPECT_LT((box.min - Vector3d(-2, 0, 0)).norm(), 1e-6);  // the pin's radius about x = 0
  EXPECT_NEAR(box.max.x(), 110.0, 1e-6);  // the second block at x = 100
  EXPECT_NEAR(box.max.y(), 50.0, 1e-6);   // the pin turned about x, along -y from y = 50
  EXPECT_NEAR(box.max.z(), 30.0, 1e-6);
  EXPECT_TRUE(AnalyseClosure(all.loaded.mesh).closed);
}

std::string ErrorOf(const fs::path& file) {
  try {
    ReadStepAssembly(file, Units::kMillimetre, {});
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.what();
  }
  return "no error";
}

TEST(StepReader, BadFilesAreInputErrorsNamingTheFileAndTheFault) {
  const fs::path not_step = Scratch("not.step");
  std::ofstream(not_step) << "solid cube\nendsolid cube\n";
  EXPECT_NE(ErrorOf(not_step).find("not a STEP file"), std::string::npos) << ErrorOf(not_step);

  const fs::path empty = Scratch("empty.stp");
  std::ofstream{empty};
  EXPECT_NE(ErrorOf(empty).find("empty"), std::string::npos) << ErrorOf(empty);

  EXPECT_NE(ErrorOf(Scratch("missing.step")).find("no such file"), std::string::npos);

  // Cut off in the middle of the data section.
  std::ifstream in(FileIn(step::StepUnit::kMillimetre), std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path truncated = Scratch("truncated.step");
  std::ofstream(truncated, std::ios::binary) << whole.substr(0, whole.size() / 2);
  const std::string message = ErrorOf(truncated);
  EXPECT_TRUE(message.find("OCCT") != std::string::npos || message.find("no product") != std::string::npos ||
              message.find("no solid") != std::string::npos || message.find("no shape") != std::string::npos)
      << message;

  // A header with no data: no product.
  const fs::path hollow = Scratch("hollow.step");
  std::ofstream(hollow) << "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
                           "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n";
  EXPECT_NE(ErrorOf(hollow).find("no product"), std::string::npos) << ErrorOf(hollow);
}

TEST(StepReader, SceneMeshMapNamesAStepProductWithItsTessellation) {
  const fs::path file = FileIn(step::StepUnit::kInch);
  const std::string yaml =
      "format: 1\nunits: mm\nrobot:\n  mesh: {file: " + file.filename().string() +
      ", product: pin, tessellation: {linear: 0.05, angular_deg: 10}}\n  start: {position: [0, 0, 0]}\n"
      "  goal: {position: [0, 0, 100]}\nparts:\n  - name: wall\n    mesh: " + file.filename().string() + "\n";
  const Scene scene = ParseSceneYaml(yaml, "scene.yaml", file.parent_path());
  ASSERT_EQ(scene.robot.cad_sources.size(), 1u);
  EXPECT_EQ(scene.robot.cad_sources[0].linear, 0.05);
  EXPECT_EQ(scene.robot.cad_sources[0].angular_deg, 10.0);
  EXPECT_NEAR(scene.robot.mesh.Bounds().max.z(), 10.0, 1e-9);  // inches in the file, mm here
  EXPECT_NEAR(scene.parts[0].mesh.Bounds().max.x(), 110.0, 1e-9);

  const auto error = [&](const std::string& text) -> std::string {
    try {
      ParseSceneYaml(text, "scene.yaml", file.parent_path());
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  std::string bad = yaml;
  bad.replace(bad.find("product: pin"), 12, "product: peg");
  EXPECT_NE(error(bad).find("scene.yaml:4: robot.mesh.file: "), std::string::npos) << error(bad);
  EXPECT_NE(error(bad).find("no product or instance is named \"peg\""), std::string::npos) << error(bad);
  bad = yaml;
  bad.replace(bad.find("linear: 0.05"), 12, "linear: -1");
  EXPECT_NE(error(bad).find("robot.mesh.tessellation.linear: must be a positive length"), std::string::npos)
      << error(bad);
  bad = yaml;
  bad.replace(bad.find("product: pin"), 12, "produkt: pin");
  EXPECT_NE(error(bad).find("unknown key \"produkt\" (allowed: file, product, tessellation)"), std::string::npos)
      << error(bad);
}

}  // namespace
}  // namespace nudge

// Tests of core/scene/ompl_cfg.cpp: small problems of our own (tests/data/cfg, meshes from
// tests/data/meshes) and two OMPL.app problems, read from NUDGE_OMPLAPP_DIR when present.

#include "core/scene/ompl_cfg.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/util/input_error.h"
#include "core/scene/mesh_loader.h"

namespace nudge {
namespace {

const std::filesystem::path kCfg = std::filesystem::path(NUDGE_TEST_DATA_DIR) / "cfg";
const std::filesystem::path kMeshes = std::filesystem::path(NUDGE_TEST_DATA_DIR) / "meshes";
const std::filesystem::path kOmplApp = NUDGE_OMPLAPP_DIR;

Eigen::Vector3d VertexMean(const TriangleMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) sum += v;
  return sum / static_cast<double>(mesh.vertices.size());
}

InputError LoadError(const std::string& name) {
  try {
    LoadOmplCfg(kCfg / name);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (kCfg / name).string());
    return e;
  }
  ADD_FAILURE() << name << " loaded without an error";
  return InputError("", std::nullopt, "", "");
}

TEST(OmplCfg, ReadsAProblem) {
  const Scene scene = LoadOmplCfg(kCfg / "good.cfg");
  EXPECT_EQ(scene.name, "good");  // no name key: the file's stem
  EXPECT_EQ(scene.source_file, kCfg / "good.cfg");
  EXPECT_EQ(scene.units, Units::kUnspecified);

  // Robot: octahedron.obj, recentred on OMPL.app's reference point. Every apex of the
  // octahedron is counted 4 times in that mean (see mesh_loader_test), so it is the mean
  // of the 6 apexes, the loaded mesh's 6 vertices: their mean becomes the origin.
  EXPECT_EQ(scene.robot.name, "octahedron");
  ASSERT_EQ(scene.robot.mesh_files.size(), 1u);
  EXPECT_EQ(scene.robot.mesh_files[0], kCfg / "../meshes/octahedron.obj");
  EXPECT_EQ(scene.robot.mesh.TriangleCount(), 8u);
  EXPECT_EQ(scene.robot.stats.triangles_kept, 8u);
  EXPECT_LT(VertexMean(scene.robot.mesh).norm(), 1e-12);
  const Eigen::Vector3d apex_mean(2.625 / 6, 2.5 / 6, 3.0 / 6);
  EXPECT_LT((scene.robot.mesh.Bounds().max - (Eigen::Vector3d(2.5, 3.0, 4.0) - apex_mean)).norm(),
            1e-12);

  // start: (1.5, -2, 3.25), pi/2 about (0, 0, 2); goal: (10, +20, 30), theta 0 with a zero
  // axis, which is the identity.
  EXPECT_EQ(scene.robot.start.position, Eigen::Vector3d(1.5, -2.0, 3.25));
  const Eigen::Quaterniond quarter_turn_z(std::cos(std::numbers::pi / 4), 0, 0,
                                          std::sin(std::numbers::pi / 4));
  EXPECT_NEAR(scene.robot.start.rotation.angularDistance(quarter_turn_z), 0.0, 1e-12);
  EXPECT_LT(
      (scene.robot.start.rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(),
      1e-12);
  EXPECT_EQ(scene.robot.goal.position, Eigen::Vector3d(10.0, 20.0, 30.0));
  EXPECT_EQ(scene.robot.goal.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());

  // World: one passive part at the identity, its mesh as in the file.
  ASSERT_EQ(scene.parts.size(), 1u);
  const Part& world = scene.parts[0];
  EXPECT_EQ(world.name, "world");
  EXPECT_FALSE(world.Active());
  EXPECT_EQ(world.pose.position, Eigen::Vector3d::Zero());
  EXPECT_EQ(world.pose.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(world.mesh.Bounds().min, Eigen::Vector3d(-1.5, -2.0, -3.5));
  EXPECT_EQ(world.mesh.Bounds().max, Eigen::Vector3d(2.5, 3.0, 4.0));
  EXPECT_EQ(world.mesh_files.at(0), kCfg / "../meshes/octahedron_binary.stl");

  EXPECT_TRUE(scene.bounds.from_file);
  EXPECT_EQ(scene.bounds.min, Eigen::Vector3d(-50.0, -40.5, -30.0));
  EXPECT_EQ(scene.bounds.max, Eigen::Vector3d(50.0, 60.0, 100.0));
}

TEST(OmplCfg, NameKeyNamesTheScene) {
  EXPECT_EQ(LoadOmplCfg(kCfg / "named.cfg").name, "custom name");
}

TEST(OmplCfg, MissingKeyIsNamed) {
  const InputError e = LoadError("missing_key.cfg");
  EXPECT_EQ(e.key(), "goal.z");
  EXPECT_FALSE(e.line().has_value());
  EXPECT_EQ(std::string(e.what()),
            (kCfg / "missing_key.cfg").string() + ": goal.z: required key missing from [problem]");
}

TEST(OmplCfg, BadNumberGivesFileLineAndKey) {
  const InputError e = LoadError("bad_number.cfg");
  EXPECT_EQ(std::string(e.what()), (kCfg / "bad_number.cfg").string() +
                                       ":5: start.y: expected a finite number, got \"-2.0.1\"");
}

TEST(OmplCfg, UnknownProblemKeyIsRejected) {
  const InputError e = LoadError("unknown_key.cfg");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "strat.x");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
}

TEST(OmplCfg, DuplicateKeyIsRejected) {
  const InputError e = LoadError("duplicate_key.cfg");
  EXPECT_EQ(e.line(), 26);
  EXPECT_EQ(e.key(), "start.x");
  EXPECT_NE(e.message().find("first on line 4"), std::string::npos) << e.what();
}

TEST(OmplCfg, ZeroAxisWithNonZeroAngleIsRejected) {
  const InputError e = LoadError("zero_axis.cfg");
  EXPECT_EQ(e.line(), 8);  // start.axis.x
  EXPECT_EQ(e.key(), "start.axis");
  EXPECT_NE(e.message().find("rotation axis is zero"), std::string::npos) << e.what();
}

TEST(OmplCfg, InvertedVolumeIsRejected) {
  const InputError e = LoadError("inverted_volume.cfg");
  EXPECT_EQ(e.line(), 22);
  EXPECT_EQ(e.key(), "volume.max.y");
}

TEST(OmplCfg, KeyOutsideASectionIsRejected) {
  const InputError e = LoadError("outside_section.cfg");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "robot");
}

TEST(OmplCfg, MeshErrorsNameTheCfgLineAndTheMeshFile) {
  const InputError missing = LoadError("missing_mesh.cfg");
  EXPECT_EQ(missing.line(), 2);
  EXPECT_EQ(missing.key(), "robot");
  EXPECT_NE(missing.message().find("no_such_robot.obj: cannot read mesh: no such file"),
            std::string::npos)
      << missing.what();
  const InputError nan = LoadError("nan_mesh.cfg");
  EXPECT_EQ(nan.key(), "robot");
  EXPECT_NE(nan.message().find("nan.obj: non-finite vertex coordinate"), std::string::npos)
      << nan.what();
}

TEST(OmplCfg, MissingCfgFileIsNamed) {
  const InputError e = LoadError("no_such_problem.cfg");
  EXPECT_EQ(e.message(), "cannot read OMPL.app problem file: No such file or directory");
}

// --- OMPL.app problems --------------------------------------------------------------
//
// Mesh counts verified outside this test: faces, triangles and lines by summing the count
// attributes of <triangles> and <lines> over the geometries the <node>s instance (python
// over the XML; it agrees with assimp), degenerate/duplicate/kept counts with a separate
// python implementation of the cleaning rules on the XML coordinates.

// clang-format off
#define SKIP_WITHOUT_OMPLAPP()                                  \
  if (!std::filesystem::is_directory(kOmplApp))                 \
  GTEST_SKIP() << "OMPL.app problems not found at " << kOmplApp \
               << " (NUDGE_OMPLAPP_DIR); skipping"
// clang-format on

TEST(OmplCfgOmplApp, Alpha15) {
  SKIP_WITHOUT_OMPLAPP();
  const std::filesystem::path cfg = kOmplApp / "alpha-1.5.cfg";
  const Scene scene = LoadOmplCfg(cfg);
  EXPECT_EQ(scene.name, "alpha-1.5");
  EXPECT_EQ(scene.units, Units::kUnspecified);

  EXPECT_EQ(scene.robot.name, "alpha_robot");
  EXPECT_EQ(scene.robot.stats.faces_in_file, 5576u);
  EXPECT_EQ(scene.robot.stats.triangles_read, 2016u);
  EXPECT_EQ(scene.robot.stats.non_triangle_primitives, 3560u);
  EXPECT_EQ(scene.robot.stats.opposite_duplicates_merged, 1008u);
  EXPECT_EQ(scene.robot.mesh.TriangleCount(), 1008u);

  // Recentred on the reference point (-21.9099, -11.1070, -14.1355).
  const LoadedMesh raw = LoadMeshFile(kOmplApp / "alpha_robot.dae");
  const Eigen::Vector3d shift = raw.mesh.Bounds().min - scene.robot.mesh.Bounds().min;
  EXPECT_NEAR(shift.x(), -21.9099, 1e-3);
  EXPECT_NEAR(shift.y(), -11.1070, 1e-3);
  EXPECT_NEAR(shift.z(), -14.1355, 1e-3);

  EXPECT_EQ(scene.robot.start.position, Eigen::Vector3d(-21.91, -4.11, -14.14));
  EXPECT_EQ(scene.robot.goal.position, Eigen::Vector3d(-21.91, -4.11, 68.86));
  EXPECT_EQ(scene.robot.start.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(scene.robot.goal.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());

  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_EQ(scene.parts[0].name, "world");
  EXPECT_EQ(scene.parts[0].stats.faces_in_file, 5570u);
  EXPECT_EQ(scene.parts[0].stats.triangles_read, 2016u);
  EXPECT_EQ(scene.parts[0].stats.non_triangle_primitives, 3554u);
  EXPECT_EQ(scene.parts[0].mesh.TriangleCount(), 1008u);

  EXPECT_TRUE(scene.bounds.from_file);
  EXPECT_EQ(scene.bounds.min, Eigen::Vector3d(-281.64, -119.64, -176.86));
  EXPECT_EQ(scene.bounds.max, Eigen::Vector3d(189.05, 189.18, 174.86));
}

TEST(OmplCfgOmplApp, Twistycool) {
  SKIP_WITHOUT_OMPLAPP();
  const Scene scene = LoadOmplCfg(kOmplApp / "Twistycool.cfg");
  EXPECT_EQ(scene.name, "Twistycool");
  EXPECT_EQ(scene.robot.name, "Twistycool_robot");
  // Twistycool_robot.dae: 56 triangles and 24 lines, every triangle twice.
  EXPECT_EQ(scene.robot.stats.faces_in_file, 80u);
  EXPECT_EQ(scene.robot.stats.triangles_read, 56u);
  EXPECT_EQ(scene.robot.stats.non_triangle_primitives, 24u);
  EXPECT_EQ(scene.robot.stats.opposite_duplicates_merged, 28u);
  EXPECT_EQ(scene.robot.mesh.TriangleCount(), 28u);
  // Twistycool_env.dae: 176 triangles, 120 lines, 2 degenerate triangles, 87 doubled.
  const Part& world = scene.parts.at(0);
  EXPECT_EQ(world.stats.faces_in_file, 296u);
  EXPECT_EQ(world.stats.triangles_read, 176u);
  EXPECT_EQ(world.stats.non_triangle_primitives, 120u);
  EXPECT_EQ(world.stats.degenerate_dropped, 2u);
  EXPECT_EQ(world.stats.opposite_duplicates_merged, 87u);
  EXPECT_EQ(world.mesh.TriangleCount(), 87u);

  EXPECT_EQ(scene.robot.start.position, Eigen::Vector3d(270.0, 160.0, -200.0));
  EXPECT_EQ(scene.robot.goal.position, Eigen::Vector3d(270.0, 160.0, -400.0));
  EXPECT_EQ(scene.robot.start.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(scene.bounds.min, Eigen::Vector3d(53.46, -21.25, -476.86));
  EXPECT_EQ(scene.bounds.max, Eigen::Vector3d(402.96, 269.25, -91.0));
}

TEST(OmplCfgOmplApp, EveryBundledProblemLoads) {
  SKIP_WITHOUT_OMPLAPP();
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kOmplApp)) {
    if (entry.path().extension() != ".cfg") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene scene = LoadOmplCfg(entry.path());
    EXPECT_GT(scene.robot.mesh.TriangleCount(), 0u);
    EXPECT_EQ(scene.parts.size(), 1u);
    ++count;
  }
  EXPECT_GT(count, 0);
}

TEST(OmplCfgOmplApp, ApartmentRotationAboutMinusZ) {
  SKIP_WITHOUT_OMPLAPP();
  // Apartment.cfg: name=apartment_piano, start.theta = 3.12413936107 about (0, 0, -1).
  const Scene scene = LoadOmplCfg(kOmplApp / "Apartment.cfg");
  EXPECT_EQ(scene.name, "apartment_piano");
  const Eigen::AngleAxisd expected(3.12413936107, -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(scene.robot.start.rotation.angularDistance(Eigen::Quaterniond(expected)), 0.0, 1e-12);
}

}  // namespace
}  // namespace nudge

// Tests of core/scene/mesh_loader.cpp against hand-derived answers. The meshes are in
// tests/data/meshes, written by make_meshes.py there; the octahedron below is written out
// again here by hand so that the test does not trust the generator.

#include "core/scene/mesh_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/util/input_error.h"
#include "core/util/isolated_call.h"
#include "core/geometry/mesh_closure.h"

namespace nudge {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(NUDGE_TEST_DATA_DIR) / "meshes";
const std::filesystem::path kOmplApp = NUDGE_OMPLAPP_DIR;

using Point = std::array<double, 3>;
/// A triangle by its corner positions, rotated so the smallest corner comes first: equal
/// for the same triangle whatever its index rotation, different for the opposite winding.
using Triangle = std::array<Point, 3>;

Triangle Canonical(Point a, Point b, Point c) {
  Triangle t = {a, b, c};
  const auto smallest = std::min_element(t.begin(), t.end()) - t.begin();
  std::rotate(t.begin(), t.begin() + smallest, t.end());
  return t;
}

std::multiset<Triangle> TriangleSet(const TriangleMesh& mesh) {
  std::multiset<Triangle> out;
  for (const auto& t : mesh.triangles) {
    auto p = [&](int k) {
      const Eigen::Vector3d& v = mesh.vertices[t[k]];
      return Point{v.x(), v.y(), v.z()};
    };
    out.insert(Canonical(p(0), p(1), p(2)));
  }
  return out;
}

// The irregular octahedron every format holds: apexes along +x, -x, +y, -y, +z, -z,
// coordinates binary fractions (exact in float), faces wound outwards.
const std::array<Point, 6> kOctahedron = {{{2.5, 0.25, 0.75},
                                           {-1.5, 0.5, 0.25},
                                           {0.5, 3.0, 0.5},
                                           {0.25, -2.0, 1.0},
                                           {0.75, 0.5, 4.0},
                                           {0.125, 0.25, -3.5}}};
const std::array<std::array<int, 3>, 8> kOctahedronFaces = {
    {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};

std::multiset<Triangle> OctahedronSet(double x_sign = 1.0) {
  std::multiset<Triangle> out;
  for (const auto& f : kOctahedronFaces) {
    auto p = [&](int k) {
      Point q = kOctahedron[f[k]];
      q[0] *= x_sign;
      return q;
    };
    // A mirror image keeps outward faces only with two corners swapped.
    if (x_sign > 0)
      out.insert(Canonical(p(0), p(1), p(2)));
    else
      out.insert(Canonical(p(0), p(2), p(1)));
  }
  return out;
}

/// Signed volume enclosed by a closed mesh (positive when wound outwards).
double SignedVolume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return v;
}

/// Runs f, expects an InputError naming `file` (and perhaps a line), returns its what().
template <typename F>
std::string ExpectInputError(const std::filesystem::path& file, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    // "file: message", or "file:line: message" for a raw-file check of a text format.
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":", 0), 0u) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << file;
  return "";
}

class EveryFormat : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryFormat, LoadsTheOctahedron) {
  const LoadedMesh loaded = LoadMeshFile(kMeshes / GetParam());
  EXPECT_EQ(TriangleSet(loaded.mesh), OctahedronSet());
  EXPECT_EQ(loaded.mesh.vertices.size(), 6u) << "vertices merged by position";
  EXPECT_EQ(loaded.stats.triangles_read, 8u);
  EXPECT_EQ(loaded.stats.triangles_kept, 8u);
  EXPECT_EQ(loaded.stats.degenerate_dropped, 0u);
  EXPECT_EQ(loaded.stats.opposite_duplicates_merged, 0u);
  EXPECT_EQ(loaded.stats.exact_duplicates_dropped, 0u);
  EXPECT_NEAR(SignedVolume(loaded.mesh),
              SignedVolume(LoadMeshFile(kMeshes / "octahedron.obj").mesh), 1e-12);
  EXPECT_GT(SignedVolume(loaded.mesh), 0.0);
}

INSTANTIATE_TEST_SUITE_P(MeshLoader, EveryFormat,
                         ::testing::Values("octahedron_ascii.stl", "octahedron_binary.stl",
                                           "octahedron.obj", "octahedron.ply", "octahedron.dae",
                                           "unit_only.dae"));

// LoadMeshFile reads in a child process (core/util/isolated_call.h); the mesh, counts and
// errors that come back are exactly those of a read in this process.
TEST(MeshLoader, IsolatedReadGivesExactlyWhatAReadHereGives) {
  struct Isolation {
    ~Isolation() { SetParserIsolation(true); }
  } restore;
  for (const char* name : {"octahedron_binary.stl", "octahedron.dae", "mirrored.dae",
                           "duplicates.obj", "degenerate.obj", "signed_zero.obj",
                           "touching_boxes.stl"}) {
    const std::filesystem::path file = kMeshes / name;
    SetParserIsolation(true);
    const LoadedMesh isolated = LoadMeshFile(file);
    const Eigen::Vector3d isolated_reference = OmplAppReferencePoint(file);
    SetParserIsolation(false);
    const LoadedMesh here = LoadMeshFile(file);
    EXPECT_EQ(isolated.mesh.vertices, here.mesh.vertices) << name;
    EXPECT_EQ(isolated.mesh.triangles, here.mesh.triangles) << name;
    EXPECT_EQ(isolated.mesh.reversed_copies, here.mesh.reversed_copies) << name;
    EXPECT_EQ(isolated.stats.faces_in_file, here.stats.faces_in_file) << name;
    EXPECT_EQ(isolated.stats.triangles_read, here.stats.triangles_read) << name;
    EXPECT_EQ(isolated.stats.non_triangle_primitives, here.stats.non_triangle_primitives);
    EXPECT_EQ(isolated.stats.degenerate_dropped, here.stats.degenerate_dropped) << name;
    EXPECT_EQ(isolated.stats.opposite_duplicates_merged, here.stats.opposite_duplicates_merged);
    EXPECT_EQ(isolated.stats.exact_duplicates_dropped, here.stats.exact_duplicates_dropped);
    EXPECT_EQ(isolated.stats.triangles_kept, here.stats.triangles_kept) << name;
    EXPECT_EQ(isolated_reference, OmplAppReferencePoint(file)) << name;
    EXPECT_GT(here.mesh.triangles.size(), 0u) << name;
  }
  const std::filesystem::path missing = kMeshes / "no_such_mesh.stl";
  SetParserIsolation(true);
  const std::string isolated_error = ExpectInputError(missing, [&] { LoadMeshFile(missing); });
  SetParserIsolation(false);
  EXPECT_EQ(isolated_error, ExpectInputError(missing, [&] { LoadMeshFile(missing); }));
}

// assimp 5.2 never finishes these PLYs (found by the mesh fuzz target): assimp_hangs.ply,
// 228 bytes, a mangled ASCII header and body; assimp_hangs_2.ply, 357 bytes, its
// `end_header` misspelt and a second one after NUL bytes (CI fuzz run, 2026-12-13);
// assimp_hangs_3.ply, 214 bytes, a cube whose header's last property runs into
// `end_header` ("propend_header"; CI fuzz run, 2026-12-13; `nudge check` stopped at 60 s);
// assimp_hangs_4.ply, 210 bytes, a cube without its vertex lines whose first face runs on
// from `end_header` ("end_header3 0 5 4"; CI fuzz run, 2026-12-14). The PLY header check
// (core/scene/mesh_file_checks.h) now refuses each at once, naming the header line, before
// assimp reads it; the isolated reader's time limit is tested in isolated_call_test.cpp.
TEST(MeshLoader, FilesAssimpNeverFinishesAreRefusedAtTheirHeaderLine) {
  const struct {
    const char* name;
    const char* says;
  } cases[] = {
      {"assimp_hangs.ply", ":3: PLY: an element line is `element NAME COUNT`"},
      {"assimp_hangs_2.ply", ":4: PLY: unknown header line \"prope[ty\""},
      {"assimp_hangs_3.ply", ":5: PLY: unknown header line \"propend_header\""},
      {"assimp_hangs_4.ply", ":9: PLY: unknown header line \"end_header3\""},
  };
  for (const auto& c : cases) {
    const std::filesystem::path file = kMeshes / c.name;
    const std::string what = ExpectInputError(file, [&] { LoadMeshFile(file); });
    EXPECT_NE(what.find(c.says), std::string::npos) << what;
  }
}

// assimp 5.2 reads past its buffers on this 315-byte OFF (an OFF header over OBJ lines;
// found by the CI fuzz run) and dies with SIGSEGV; the OFF check refuses its first face
// line that is not one, before assimp reads it.
TEST(MeshLoader, AFileThatCrashesAssimpIsRefusedAtItsFirstBadLine) {
  const std::filesystem::path file = kMeshes / "assimp_crashes.off";
  const std::string what = ExpectInputError(file, [&] { LoadMeshFile(file); });
  EXPECT_NE(what.find(":13: OFF: face 3: vertex index \"v\" is not a non-negative integer"),
            std::string::npos)
      << what;
}

// The damage assimp read without a word, changing the geometry (issue 18): each refused by
// LoadMeshFile and OmplAppReferencePoint, isolated or not, naming file and line
// (the cases in full are in mesh_file_checks_test.cpp and the bad-input corpus).
TEST(MeshLoader, DamageAssimpWouldReadSilentlyIsRefusedNamingTheLine) {
  struct Isolation {
    ~Isolation() { SetParserIsolation(true); }
  } restore;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "nudge_mesh_loader_test_damage";
  std::filesystem::create_directories(dir);
  const struct {
    const char* name;
    const char* text;
    const char* says;
  } cases[] = {
      // assimp clamped the 7 to vertex 3, the last one.
      {"clamped.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 7\n",
       ":8: OFF: face 2 uses vertex 7 but the file has 4 vertices (numbered 0 to 3)"},
      // assimp kept the facets before the cut.
      {"cut.stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
       "endloop\nendfacet\n",
       ":1: ASCII STL: the solid begun here has no `endsolid`: the file ends after 1 facet"},
      // assimp read 255 indices, the missing 252 as vertex 0.
      {"count.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n255 0 1 2\n",
       ":13: PLY: face 1 of 1: list vertex_indices declares 255 values but the line holds 3"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::filesystem::path file = dir / c.name;
    std::ofstream(file, std::ios::binary) << c.text;
    for (bool isolated : {true, false}) {
      SetParserIsolation(isolated);
      EXPECT_NE(ExpectInputError(file, [&] { LoadMeshFile(file); }).find(c.says),
                std::string::npos);
      EXPECT_NE(ExpectInputError(file, [&] { OmplAppReferencePoint(file); }).find(c.says),
                std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(MeshLoader, ColladaUnitThatIsNotPositiveIsRefused) {
  // unit_only.dae with its unit made -1, which assimp turned into a point reflection.
  std::string text;
  {
    std::ifstream in(kMeshes / "unit_only.dae", std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string unit = "meter=\"0.0254\"";
  ASSERT_NE(text.find(unit), std::string::npos);
  text.replace(text.find(unit), unit.size(), "meter=\"-1\"");
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "nudge_mesh_loader_test_reflected.dae";
  std::ofstream(file, std::ios::binary) << text;
  const std::string what = ExpectInputError(file, [&] { LoadMeshFile(file); });
  EXPECT_NE(what.find(":5: COLLADA <unit meter=\"-1\">: the unit must be a positive, finite "
                      "number of meters (assimp would reflect the mesh through the origin)"),
            std::string::npos)
      << what;
  std::filesystem::remove(file);
}

TEST(MeshLoader, SymbolicLinkLoopsAndDanglingLinksAreSaidInWords) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "nudge_mesh_loader_test_links";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_symlink("b.stl", dir / "a.stl");
  std::filesystem::create_symlink("a.stl", dir / "b.stl");
  std::filesystem::create_symlink("gone.stl", dir / "dangling.stl");
  std::string what = ExpectInputError(dir / "a.stl", [&] { LoadMeshFile(dir / "a.stl"); });
  EXPECT_NE(what.find(": cannot read mesh: too many levels of symbolic links (the links form a "
                      "loop)"),
            std::string::npos)
      << what;
  what = ExpectInputError(dir / "dangling.stl", [&] { LoadMeshFile(dir / "dangling.stl"); });
  EXPECT_NE(what.find(": cannot read mesh: it is a symbolic link to \"gone.stl\", which does "
                      "not exist"),
            std::string::npos)
      << what;
  std::filesystem::remove_all(dir);
}

TEST(MeshLoader, ColladaAppliesNodeTransformsAndUpAxisButNotTheUnit) {
  // octahedron.dae: <unit meter="0.01">, Z_UP, a node translating by (10, 20, 30) holding
  // one that scales by 2 and turns 90 degrees about z. A loaded point (a, b, c) is the
  // file point ((-20 - c) / 2, (10 - a) / 2, (b - 30) / 2); e.g. the file's first vertex
  // (-10.375, 3.75, -14.875) -> 2 Rz90: (-7.5, -20.75, -29.75) -> + (10, 20, 30):
  // (2.5, -0.75, 0.25) -> Z_UP (x, z, -y): (2.5, 0.25, 0.75). With the unit applied it
  // would be 0.01 times that.
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "octahedron.dae");
  EXPECT_EQ(TriangleSet(loaded.mesh), OctahedronSet());
  const Aabb box = loaded.mesh.Bounds();
  EXPECT_EQ(box.min, Eigen::Vector3d(-1.5, -2.0, -3.5));
  EXPECT_EQ(box.max, Eigen::Vector3d(2.5, 3.0, 4.0));
  // The file also holds two line segments: faces, but not geometry.
  EXPECT_EQ(loaded.stats.faces_in_file, 10u);
  EXPECT_EQ(loaded.stats.non_triangle_primitives, 2u);
  EXPECT_EQ(loaded.stats.triangles_read, 8u);
}

TEST(MeshLoader, ColladaUnitAloneLeavesCoordinatesAsWritten) {
  // unit_only.dae: the octahedron's own coordinates in inches (meter="0.0254"), Y_UP.
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "unit_only.dae");
  std::set<Point> vertices;
  for (const auto& v : loaded.mesh.vertices) vertices.insert({v.x(), v.y(), v.z()});
  EXPECT_EQ(vertices, std::set<Point>(kOctahedron.begin(), kOctahedron.end()));
}

TEST(MeshLoader, MirroringNodeKeepsOutwardWinding) {
  // mirrored.dae: the octahedron under the node matrix diag(-1, 1, 1).
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "mirrored.dae");
  EXPECT_EQ(TriangleSet(loaded.mesh), OctahedronSet(-1.0));
  EXPECT_NEAR(SignedVolume(loaded.mesh),
              SignedVolume(LoadMeshFile(kMeshes / "octahedron.obj").mesh), 1e-12);
}

TEST(MeshLoader, PolygonsAreTriangulated) {
  // quad.obj: one planar quad (0,0,0) (2,0,0) (2,1,0) (0,1,0); whichever diagonal assimp
  // picks, two triangles of total area 2 on the four corners.
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "quad.obj");
  EXPECT_EQ(loaded.stats.faces_in_file, 1u);
  EXPECT_EQ(loaded.stats.triangles_read, 2u);
  ASSERT_EQ(loaded.mesh.TriangleCount(), 2u);
  EXPECT_EQ(loaded.mesh.vertices.size(), 4u);
  double area = 0.0;
  for (const auto& t : loaded.mesh.triangles) {
    const auto& v = loaded.mesh.vertices;
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    EXPECT_GT(n.z(), 0.0) << "winding of the quad kept";
    area += 0.5 * n.norm();
  }
  EXPECT_DOUBLE_EQ(area, 2.0);
}

TEST(MeshLoader, DegenerateTrianglesAreDroppedAndCounted) {
  // degenerate.obj: a good triangle, a sliver 1e-6 high over a base of 2 (kept: relative
  // area 2.5e-7, far above the 1e-12 threshold), and three degenerate ones: a repeated
  // index, two corners at one position, three exactly collinear corners.
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "degenerate.obj");
  EXPECT_EQ(loaded.stats.triangles_read, 5u);
  EXPECT_EQ(loaded.stats.degenerate_dropped, 3u);
  EXPECT_EQ(loaded.stats.triangles_kept, 2u);
  const std::multiset<Triangle> expected = {
      Canonical({0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
      Canonical({0, 0, 0}, {1, 0, 0}, {2, static_cast<double>(1e-6f), 0})};
  EXPECT_EQ(TriangleSet(loaded.mesh), expected);
  EXPECT_EQ(loaded.mesh.vertices.size(), 4u) << "vertices only dropped triangles used are gone";
}

TEST(MeshLoader, OppositeWindingDuplicatesAreMerged) {
  // duplicates.obj: the 8 octahedron faces, the same 8 reversed (as SketchUp exports every
  // face), then two of them a third time with their first winding.
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "duplicates.obj");
  EXPECT_EQ(loaded.stats.triangles_read, 18u);
  EXPECT_EQ(loaded.stats.opposite_duplicates_merged, 8u);
  EXPECT_EQ(loaded.stats.exact_duplicates_dropped, 2u);
  EXPECT_EQ(loaded.stats.triangles_kept, 8u);
  EXPECT_EQ(TriangleSet(loaded.mesh), OctahedronSet()) << "the first winding read is kept";
}

TEST(MeshLoader, ReversedCopiesAreSetAsideForTheShells) {
  // duplicates.obj: each of the 8 faces once reversed (set aside), two a third time with
  // their first winding (dropped).
  const LoadedMesh doubled = LoadMeshFile(kMeshes / "duplicates.obj");
  ASSERT_EQ(doubled.mesh.reversed_copies.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const auto& t = doubled.mesh.triangles[i];
    EXPECT_EQ(doubled.mesh.reversed_copies[i], (std::array<std::uint32_t, 3>{t[0], t[2], t[1]})) << i;
  }
  EXPECT_EQ(AnalyseClosure(doubled.mesh).shells, 1u) << "a doubled solid is one shell";
  // touching_boxes.stl: three unit boxes in an L, one after another in one file; the
  // second and third each repeat a face of the first, reversed.
  const LoadedMesh l = LoadMeshFile(kMeshes / "touching_boxes.stl");
  EXPECT_EQ(l.stats.triangles_read, 36u);
  EXPECT_EQ(l.stats.opposite_duplicates_merged, 4u);
  EXPECT_EQ(l.stats.triangles_kept, 32u);
  EXPECT_EQ(l.mesh.reversed_copies.size(), 4u);
  const MeshClosure closure = AnalyseClosure(l.mesh);
  EXPECT_TRUE(closure.closed);
  EXPECT_EQ(closure.shells, 3u);
  EXPECT_EQ(closure.closed_shells, 3u);
}

TEST(MeshLoader, SignedZerosAreOneVertex) {
  // signed_zero.obj: (0, 0, 0) and (-0, 0, -0) are the same point.
  const LoadedMesh loaded = LoadMeshFile(kMeshes / "signed_zero.obj");
  EXPECT_EQ(loaded.mesh.TriangleCount(), 2u);
  EXPECT_EQ(loaded.mesh.vertices.size(), 4u);
}

TEST(MeshLoader, NonFiniteCoordinatesAreRejected) {
  // Each file holds two triangles; the second one's middle corner is not finite, which is
  // assimp's vertex 4 (STL and OBJ give each face corner its own vertex).
  for (const char* name : {"nan_ascii.stl", "nan_binary.stl", "nan.obj", "inf.obj"}) {
    SCOPED_TRACE(name);
    const std::filesystem::path file = kMeshes / name;
    const std::string what = ExpectInputError(file, [&] { LoadMeshFile(file); });
    EXPECT_NE(what.find("non-finite vertex coordinate"), std::string::npos) << what;
    EXPECT_NE(what.find("face 1, vertex 4"), std::string::npos) << what;
    ExpectInputError(file, [&] { OmplAppReferencePoint(file); });
  }
}

TEST(MeshLoader, CoordinatesThatOverflowUnderTheNodeTransformsAreRejected) {
  // nested_overflow.dae: ten nested nodes each scaling by 1e35.
  const std::filesystem::path file = kMeshes / "nested_overflow.dae";
  const std::string what = ExpectInputError(file, [&] { LoadMeshFile(file); });
  EXPECT_NE(what.find("not finite, under the transforms of node \"n9\""), std::string::npos)
      << what;
}

TEST(MeshLoader, UnreadableOrEmptyFilesAreRejectedNamingTheFile) {
  const struct {
    const char* name;
    const char* says;
  } cases[] = {
      {"empty.stl", "the STL file is empty"},  // 0 bytes
      // 300 bytes of noise, read as a binary STL's header and count
      {"garbage.stl", "binary STL: the header declares 1853959636 triangles"},
      // the header says 8 facets, 5 follow
      {"truncated.stl",
       "binary STL: the header declares 8 triangles, so the file should have 84 + 50 x 8 = "
       "484 bytes, but it has 334"},
      {"no_faces.obj", "no triangle"},          // vertices only
      {"lines_only.obj", "no triangle"},        // a polyline
      {"no_such_file.stl", "no such file"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::filesystem::path file = kMeshes / c.name;
    const std::string what = ExpectInputError(file, [&] { LoadMeshFile(file); });
    EXPECT_NE(what.find(c.says), std::string::npos) << what;
  }
  const std::string what = ExpectInputError(kMeshes, [&] { LoadMeshFile(kMeshes); });
  EXPECT_NE(what.find("not a regular file"), std::string::npos) << what;
}

TEST(MeshLoader, LinePrimitivesCountAsFacesButNotGeometry) {
  const std::filesystem::path file = kMeshes / "lines_only.obj";
  try {
    LoadMeshFile(file);
    FAIL() << "a mesh of lines only holds no triangle";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 faces read: 0 triangles, 2 points or lines"),
              std::string::npos)
        << e.what();
  }
}

TEST(MeshLoader, OmplAppReferencePointIsTheMeanOfImportedVertices) {
  // octahedron.obj has no normals: aiProcess_GenNormals gives each face its own normal,
  // so JoinIdenticalVertices keeps each corner of each face, and every apex, shared by 4
  // faces, is counted 4 times: the mean of the 6 apexes.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Point& p : kOctahedron) mean += Eigen::Vector3d(p[0], p[1], p[2]) / 6.0;
  EXPECT_LT((OmplAppReferencePoint(kMeshes / "octahedron.obj") - mean).norm(), 1e-12);
  EXPECT_LT((OmplAppReferencePoint(kMeshes / "octahedron_binary.stl") - mean).norm(), 1e-12);

  // octahedron.dae also holds the lines (apex 0, apex 1) and (apex 1, apex 2), a mesh of
  // their own whose joined vertices are apexes 0, 1, 2: (4 * sum + p0 + p1 + p2) / 27, in
  // the frame LoadMeshFile returns (up axis converted, unit undone).
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Point& p : kOctahedron) sum += Eigen::Vector3d(p[0], p[1], p[2]);
  Eigen::Vector3d lines = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    lines += Eigen::Vector3d(kOctahedron[i][0], kOctahedron[i][1], kOctahedron[i][2]);
  const Eigen::Vector3d expected = (4.0 * sum + lines) / 27.0;
  EXPECT_LT((OmplAppReferencePoint(kMeshes / "octahedron.dae") - expected).norm(), 1e-12);
}

TEST(MeshLoader, StatsAdd) {
  MeshLoadStats a{1, 2, 3, 4, 5, 6, 7};
  const MeshLoadStats b{10, 20, 30, 40, 50, 60, 70};
  a += b;
  EXPECT_EQ(a.faces_in_file, 11u);
  EXPECT_EQ(a.triangles_read, 22u);
  EXPECT_EQ(a.non_triangle_primitives, 33u);
  EXPECT_EQ(a.degenerate_dropped, 44u);
  EXPECT_EQ(a.opposite_duplicates_merged, 55u);
  EXPECT_EQ(a.exact_duplicates_dropped, 66u);
  EXPECT_EQ(a.triangles_kept, 77u);
}

// --- OMPL.app meshes ---------------------------------------------------------------
//
// Expected counts: faces, triangles and lines are the sums of the count attributes of
// the <triangles> and <lines> elements over the geometries each <node> instances (a
// python script over the XML agreed with assimp); degenerate, duplicate and kept counts
// come from a separate python implementation of the same rules on the XML coordinates.

// clang-format off
#define SKIP_WITHOUT_OMPLAPP()                                  \
  if (!std::filesystem::is_directory(kOmplApp))                 \
  GTEST_SKIP() << "OMPL.app problems not found at " << kOmplApp \
               << " (NUDGE_OMPLAPP_DIR); skipping"
// clang-format on

TEST(MeshLoaderOmplApp, AlphaRobot) {
  SKIP_WITHOUT_OMPLAPP();
  const LoadedMesh loaded = LoadMeshFile(kOmplApp / "alpha_robot.dae");
  EXPECT_EQ(loaded.stats.faces_in_file, 5576u);
  EXPECT_EQ(loaded.stats.triangles_read, 2016u);
  EXPECT_EQ(loaded.stats.non_triangle_primitives, 3560u);
  EXPECT_EQ(loaded.stats.degenerate_dropped, 0u);
  EXPECT_EQ(loaded.stats.opposite_duplicates_merged, 1008u);
  EXPECT_EQ(loaded.stats.exact_duplicates_dropped, 0u);
  EXPECT_EQ(loaded.stats.triangles_kept, 1008u);
  EXPECT_EQ(loaded.mesh.vertices.size(), 792u);
}

TEST(MeshLoaderOmplApp, AlphaRobotReferencePoint) {
  SKIP_WITHOUT_OMPLAPP();
  // OMPL.app's convention, in assimp's Y-up frame (../shared/SCENE-FORMAT.md).
  const Eigen::Vector3d c = OmplAppReferencePoint(kOmplApp / "alpha_robot.dae");
  EXPECT_NEAR(c.x(), -21.9099, 1e-3);
  EXPECT_NEAR(c.y(), -11.1070, 1e-3);
  EXPECT_NEAR(c.z(), -14.1355, 1e-3);
}

TEST(MeshLoaderOmplApp, MeshesWithDegenerateAndInstancedFaces) {
  SKIP_WITHOUT_OMPLAPP();
  // cubicles_env.dae holds 16 degenerate triangles (all of zero area exactly).
  const LoadedMesh cubicles = LoadMeshFile(kOmplApp / "cubicles_env.dae");
  EXPECT_EQ(cubicles.stats.faces_in_file, 626u);
  EXPECT_EQ(cubicles.stats.degenerate_dropped, 16u);
  EXPECT_EQ(cubicles.stats.opposite_duplicates_merged, 305u);
  EXPECT_EQ(cubicles.stats.triangles_kept, 305u);
  // Twistycooler_env.dae instances some geometries more than once: 253 triangles in its
  // geometries, 445 in the scene.
  const LoadedMesh cooler = LoadMeshFile(kOmplApp / "Twistycooler_env.dae");
  EXPECT_EQ(cooler.stats.faces_in_file, 447u);
  EXPECT_EQ(cooler.stats.triangles_read, 445u);
  EXPECT_EQ(cooler.stats.degenerate_dropped, 2u);
  EXPECT_EQ(cooler.stats.opposite_duplicates_merged, 171u);
  EXPECT_EQ(cooler.stats.triangles_kept, 272u);
}

}  // namespace
}  // namespace nudge

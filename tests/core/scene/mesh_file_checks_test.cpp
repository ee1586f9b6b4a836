// Tests of core/scene/mesh_file_checks.cpp: each damage the checks exist for is refused naming
// the file and line, and the valid meshes of every format (tests/data/meshes, the fuzz
// seeds) pass. The damaged files are written here from the unit cube, line by line, so
// each expected line number can be read off the text below.

#include "core/scene/mesh_file_checks.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/util/input_error.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

const fs::path kMeshes = fs::path(NUDGE_TEST_DATA_DIR) / "meshes";
const fs::path kSeeds = fs::path(NUDGE_SOURCE_DIR) / "tests/fuzz/corpus/mesh_loader_fuzz";

fs::path Scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("nudge_mesh_file_checks_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

fs::path Write(const std::string& name, const std::string& bytes) {
  const fs::path file = Scratch() / name;
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

/// The what() of the InputError CheckMeshFile throws for `file` ("" and a failure if none).
std::string Refusal(const fs::path& file) {
  try {
    CheckMeshFile(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.what();
  }
  ADD_FAILURE() << file << " passed the checks";
  return "";
}

void ExpectRefused(const std::string& name, const std::string& bytes, const std::string& says) {
  SCOPED_TRACE(name);
  const fs::path file = Write(name, bytes);
  const std::string what = Refusal(file);
  EXPECT_EQ(what.rfind(file.string() + ":", 0), 0u) << what;
  EXPECT_NE(what.find(says), std::string::npos) << what;
}

// The unit cube: 8 corners, 12 triangles wound outwards (0-based indices).
const std::array<std::array<double, 3>, 8> kCorners = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
const std::array<std::array<int, 3>, 12> kFaces = {{{0, 2, 1},
                                                    {0, 3, 2},
                                                    {4, 5, 6},
                                                    {4, 6, 7},
                                                    {0, 1, 5},
                                                    {0, 5, 4},
                                                    {1, 2, 6},
                                                    {1, 6, 5},
                                                    {2, 3, 7},
                                                    {2, 7, 6},
                                                    {3, 0, 4},
                                                    {3, 4, 7}}};

std::string Corner(int i) {
  const auto& c = kCorners[i];
  return std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
}

/// Facet k (from 1) begins on line 7 k - 5; `extra` adds a fourth vertex to facet 3.
std::string AsciiStl(int facets = 12, bool endsolid = true, bool extra = false) {
  std::string out = "solid cube\n";
  for (int k = 0; k < facets; ++k) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (int i : kFaces[k]) out += "   vertex " + Corner(i) + "\n";
    if (extra && k == 2) out += "   vertex 0.5 0.5 0.5\n";
    out += "  endloop\n endfacet\n";
  }
  return out + (endsolid ? "endsolid cube\n" : "");
}

std::string BinaryStl(std::uint32_t declared, int facets) {
  std::string out(80, ' ');
  out.append(reinterpret_cast<const char*>(&declared), 4);
  for (int k = 0; k < facets; ++k) {
    float values[12] = {};
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a)
        values[3 + 3 * v + a] = static_cast<float>(kCorners[kFaces[k][v]][a]);
    out.append(reinterpret_cast<const char*>(values), sizeof values);
    out.append(2, '\0');
  }
  return out;
}

/// Vertex i (from 0) on line i + 3, face k (from 1) on line k + 10.
std::string Off(const std::string& face_2 = "3 0 3 2") {
  std::string out = "OFF\n8 12 0\n";
  for (int i = 0; i < 8; ++i) out += Corner(i) + "\n";
  for (int k = 0; k < 12; ++k) {
    const auto& f = kFaces[k];
    out += k == 1 ? face_2.empty() ? "" : face_2 + "\n"
                  : "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                        std::to_string(f[2]) + "\n";
  }
  return out;
}

/// A 9-line header; vertex k (from 1) on line 9 + k, face k (from 1) on line 17 + k.
std::string AsciiPly(const std::string& first_face = "3 0 2 1",
                     const std::string& vertex_count = "8") {
  std::string out = "ply\nformat ascii 1.0\nelement vertex " + vertex_count +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face 12\n"
                    "property list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i) out += Corner(i) + "\n";
  out += first_face + "\n";
  for (int k = 1; k < 12; ++k)
    out += "3 " + std::to_string(kFaces[k][0]) + " " + std::to_string(kFaces[k][1]) + " " +
           std::to_string(kFaces[k][2]) + "\n";
  return out;
}

std::string BinaryPly(std::uint8_t first_count, int first_index) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nelement face 12\n"
      "property list uchar int vertex_indices\nend_header\n";
  for (const auto& c : kCorners)
    for (double a : c) {
      const float f = static_cast<float>(a);
      out.append(reinterpret_cast<const char*>(&f), 4);
    }
  for (int k = 0; k < 12; ++k) {
    out.push_back(static_cast<char>(k == 0 ? first_count : 3));
    for (int v = 0; v < 3; ++v) {
      const std::int32_t index = k == 0 && v == 0 ? first_index : kFaces[k][v];
      out.append(reinterpret_cast<const char*>(&index), 4);
    }
  }
  return out;
}

std::string Dae(const std::string& unit) {
  return "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\">\n  <asset>\n    " + unit +
         "\n  </asset>\n</COLLADA>\n";
}

class MeshFileChecks : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(Scratch()); }
};

TEST_F(MeshFileChecks, ValidMeshesOfEveryFormatPass) {
  for (const fs::path& dir : {kMeshes, kSeeds})
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      SCOPED_TRACE(e.path().string());
      // The fuzz seeds damaged on purpose, one for each check, are refused.
      if (name.rfind("damaged_", 0) == 0) {
        EXPECT_NE(Refusal(e.path()), "");
        continue;
      }
      // Files damaged on purpose for the loader's tests (tests/core/scene/mesh_loader_test.cpp).
      if (name.rfind("assimp_", 0) == 0 || name == "empty.stl" || name == "garbage.stl" ||
          name == "truncated.stl")
        continue;
      EXPECT_NO_THROW(CheckMeshFile(e.path()));
    }
  for (const auto& [name, bytes] : std::initializer_list<std::pair<const char*, std::string>>{
           {"cube_ascii.stl", AsciiStl()},
           {"cube_binary.stl", BinaryStl(12, 12)},
           // assimp reads `solid` and `endsolid` as prefixes, names run on included.
           {"run_on_name.stl", "solidcube" + AsciiStl(1, false).substr(10) + "endsolidcube\n"},
           {"cube.off", Off()},
           {"cube.ply", AsciiPly()},
           {"cube_binary.ply", BinaryPly(3, 0)},
           {"metres.dae", Dae("<unit name=\"mm\" meter=\"1e-3\"/>")},
           {"no_meter.dae", Dae("<unit name=\"m\"/>")},
           {"unitless.dae", Dae("<unitless meter=\"-1\"/>")},
           {"cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}}) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(CheckMeshFile(Write(name, bytes)));
  }
}

TEST_F(MeshFileChecks, AsciiStlFacetsAreTrianglesAndEverySolidEnds) {
  ExpectRefused("four.stl", AsciiStl(12, true, true),
                ":16: ASCII STL: facet 3 has 4 vertices; an STL facet is a triangle of exactly 3 "
                "(assimp would keep the first 3)");
  ExpectRefused("cut.stl", AsciiStl(6, false),
                ":1: ASCII STL: the solid begun here has no `endsolid`: the file ends after 6 "
                "facets");
  ExpectRefused("cut_facet.stl", AsciiStl(6, false) + " facet normal 0 0 0\n  outer loop\n",
                ":44: ASCII STL: the file ends inside facet 7");
  ExpectRefused("word.stl", "solid a\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n",
                ":4: ASCII STL: a vertex needs 3 numbers x y z on its line, got \"zero\"");
  ExpectRefused("short_vertex.stl", "solid a\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n",
                ":4: ASCII STL: a vertex needs 3 numbers x y z on its line, got fewer");
  ExpectRefused("after.stl", AsciiStl() + "facet normal 0 0 1\n",
                ":87: ASCII STL: \"facet\" where a new `solid` or the end of the file should be");
  ExpectRefused("nested.stl", "solid a\n facet normal 0 0 1\n facet normal 0 0 1\n",
                ":2: ASCII STL: facet 1 has no `endfacet` before the next facet begins");
}

TEST_F(MeshFileChecks, BinaryStlSizeIsItsHeaderCount) {
  ExpectRefused("short.stl", BinaryStl(12, 11),
                ": binary STL: the header declares 12 triangles, so the file should have 84 + "
                "50 x 12 = 684 bytes, but it has 634 (it is truncated, or its triangle count is "
                "wrong)");
  ExpectRefused("long.stl", BinaryStl(1, 2),
                ": binary STL: the header declares 1 triangle, so the file should have 84 + 50 "
                "x 1 = 134 bytes, but it has 184");
  ExpectRefused("tiny.stl", std::string(10, '\x7f'), ": not an STL file: 10 bytes, too short");
  ExpectRefused("empty.stl", "", ": the STL file is empty");
}

TEST_F(MeshFileChecks, OffIndicesAndCountsMatchTheFile) {
  ExpectRefused("index.off", Off("3 0 3 9"),
                ":12: OFF: face 2 uses vertex 9 but the file has 8 vertices (numbered 0 to 7)");
  ExpectRefused("ten.off", Off("10 0 1 2 3 4 5 6 7 0 1"),
                ":12: OFF: face 2 has 10 vertices; assimp reads OFF faces of at most 9");
  ExpectRefused("listed.off", Off("3 0 3"),
                ":12: OFF: face 2 declares 3 vertices but its line lists 2");
  ExpectRefused("zero.off", Off("0"), ":12: OFF: face 2 has no vertex");
  ExpectRefused("comment.off", Off("# a comment"),
                ":12: OFF: face 2 must begin with its vertex count, got \"#\"");
  ExpectRefused("spaces.off", Off("   "),
                ":12: OFF: face 2 must begin with its vertex count, got a line of spaces");
  ExpectRefused("missing.off", Off(""), ": OFF: the file ends after 11 of the 12 faces");
  ExpectRefused("counts.off", "OFF\n8 12\n", ":2: OFF: the counts line must hold 3 integers");
  ExpectRefused("vertex.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
                ":4: OFF: vertex 2 of 3 must begin with 3 numbers");
  ExpectRefused("extra.off", Off() + "3 0 1 2\n", ":23: OFF: data after the 12 faces");
  ExpectRefused("vertices.off", "OFF\n4000000000 1 0\n0 0 0\n",
                ": OFF: the file ends after 1 of the 4000000000 vertices");
  // Headerless and comment-led files are valid OFF, as are comments after a face's indices.
  EXPECT_NO_THROW(CheckMeshFile(Write("bare.off",
                                      "# made by hand\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n"
                                      "\n3 0 1 2 # the only face\n# end\n")));
  EXPECT_NO_THROW(CheckMeshFile(Write("inline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")));
}

TEST_F(MeshFileChecks, PlyElementsHoldWhatTheHeaderDeclares) {
  ExpectRefused("count.ply", AsciiPly("255 0 2 1"),
                ":18: PLY: face 1 of 12: list vertex_indices declares 255 values but the line "
                "holds 3");
  ExpectRefused("joined.ply", AsciiPly("3 0 2 1 3 0 3 2"),
                ":18: PLY: face 1 of 12: the line holds 8 values, its properties take 4");
  ExpectRefused("index.ply", AsciiPly("3 0 2 8"),
                ":18: PLY: face 1 of 12 uses vertex 8 but the file has 8 vertices");
  ExpectRefused("huge.ply", AsciiPly("3 0 2 1", "4000000000"),
                ":3: PLY: the header declares 4000000000 vertex elements, which take at least 6 "
                "bytes each, but the file holds");
  ExpectRefused("over.ply", AsciiPly("3 0 2 1", "5000000000"),
                ":3: PLY: element vertex declares 5000000000 items, over assimp's 2^32 - 1");
  ExpectRefused("extra.ply", AsciiPly() + "3 0 1 2\n", ":30: PLY: data after the last element");
  ExpectRefused("type.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n",
                ":4: PLY: unknown property type \"real\"");
  ExpectRefused("keyword.ply", "ply\nformat ascii 1.0\nelement vertex 1\npropend_header\n",
                ":4: PLY: unknown header line \"propend_header\"");
  ExpectRefused("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n",
                ": PLY header has no end_header line");
  ExpectRefused("binary_count.ply", BinaryPly(255, 0), ": PLY: the file ends inside face");
  ExpectRefused("binary_index.ply", BinaryPly(3, 8),
                ": PLY: face 1 of 12 uses vertex 8 but the file has 8 vertices");
  ExpectRefused("binary_negative.ply", BinaryPly(3, -1),
                ": PLY: face 1 of 12 uses vertex -1 but the file has 8 vertices");
  ExpectRefused("binary_trailing.ply", BinaryPly(3, 0) + "junk",
                ": PLY: 4 bytes after the last element the header declares");
  // A file that starts like a PLY is checked as one whatever its name (assimp reads it so).
  ExpectRefused("named.obj", AsciiPly("255 0 2 1"), ":18: PLY: face 1 of 12");
}

TEST_F(MeshFileChecks, ColladaUnitIsAPositiveFiniteNumber) {
  ExpectRefused("negative.dae", Dae("<unit name=\"unit\" meter=\"-1\"/>"),
                ":4: COLLADA <unit meter=\"-1\">: the unit must be a positive, finite number of "
                "meters (assimp would reflect the mesh through the origin)");
  ExpectRefused("zero.dae", Dae("<unit meter = '0'/>"), ":4: COLLADA <unit meter=\"0\">");
  ExpectRefused("inf.dae", Dae("<unit meter=\"inf\"/>"), ":4: COLLADA <unit meter=\"inf\">");
  ExpectRefused("nan.dae", Dae("<unit meter=\"nan\"></unit>"), ":4: COLLADA <unit meter=\"nan\">");
  ExpectRefused("word.dae", Dae("<unit\n      meter=\"one\"/>"),
                ":4: COLLADA <unit meter=\"one\">");
  ExpectRefused("caps.DAE", Dae("<unit meter=\"-0.001\"/>"), ":4: COLLADA <unit meter=\"-0.001\">");
}

}  // namespace
}  // namespace nudge

// Tests of core/scene/binary_stl.h: the plain binary STL reader gives the mesh and counts
// assimp's reader gives (LoadMeshFileThroughAssimp is the reference), bit for bit, and
// leaves every other file to assimp.

#include "core/scene/binary_stl.h"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/scene/mesh_loader.h"
#include "core/util/input_error.h"
#include "core/util/isolated_call.h"
#include "core/util/stop_signal.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;
using Facet = std::array<float, 9>;

fs::path Dir() {
  const fs::path dir = fs::temp_directory_path() / ("nudge-binary-stl-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

/// A binary STL of `facets`; the header begins with "solid" (assimp reads it as binary
/// all the same: the size decides), each normal is garbage (never read).
fs::path Write(const std::string& name, const std::vector<Facet>& facets, std::size_t extra_bytes = 0) {
  const fs::path file = Dir() / name;
  std::ofstream out(file, std::ios::binary);
  char header[80] = "solid but binary";
  out.write(header, sizeof header);
  const auto n = static_cast<std::uint32_t>(facets.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const Facet& f : facets) {
    const float normal[3] = {7.0f, -1.0f, 3.0f};
    out.write(reinterpret_cast<const char*>(normal), sizeof normal);
    out.write(reinterpret_cast<const char*>(f.data()), sizeof(float) * 9);
    const std::uint16_t attributes = 0x7fff;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  for (std::size_t i = 0; i < extra_bytes; ++i) out.put('\0');
  return file;
}

/// A closed tetrahedron, a repeat of one face with either winding, two degenerate facets,
/// and corners at -0 (the reader must give +0 where assimp's path does).
std::vector<Facet> Tricky() {
  const float z = -0.0f;
  std::vector<Facet> f = {
      {z, z, z, 1, z, 0, 0, 1, 0},  {0, 0, 0, 0, 0, 1, 1, 0, 0}, {0, 0, 0, 0, 1, 0, 0, 0, 1},
      {1, 0, 0, 0, 0, 1, 0, 1, 0},  {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0, 1, 0, 0, 0, 1, 0},
      {2, 2, 2, 3, 3, 3, 4, 4, 4},  {0.1f, 0.2f, 0.3f, 5.5f, -2.25f, 1e-7f, -3, 1e30f, 2}};
  return f;
}

void ExpectSame(const LoadedMesh& a, const LoadedMesh& b) {
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      // Bit for bit: the sign of a zero too.
      std::uint64_t x, y;
      std::memcpy(&x, &a.mesh.vertices[i][k], 8);
      std::memcpy(&y, &b.mesh.vertices[i][k], 8);
      EXPECT_EQ(x, y) << "vertex " << i << " coordinate " << k;
    }
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.reversed_copies, b.mesh.reversed_copies);
  EXPECT_EQ(a.stats.faces_in_file, b.stats.faces_in_file);
  EXPECT_EQ(a.stats.triangles_read, b.stats.triangles_read);
  EXPECT_EQ(a.stats.non_triangle_primitives, b.stats.non_triangle_primitives);
  EXPECT_EQ(a.stats.degenerate_dropped, b.stats.degenerate_dropped);
  EXPECT_EQ(a.stats.opposite_duplicates_merged, b.stats.opposite_duplicates_merged);
  EXPECT_EQ(a.stats.exact_duplicates_dropped, b.stats.exact_duplicates_dropped);
  EXPECT_EQ(a.stats.triangles_kept, b.stats.triangles_kept);
}

TEST(BinaryStl, GivesWhatAssimpGives) {
  const fs::path file = Write("tricky.stl", Tricky());
  EXPECT_EQ(PlainBinaryStlCount(file), 8u);
  const LoadedMesh plain = LoadMeshFile(file), reference = LoadMeshFileThroughAssimp(file);
  ExpectSame(plain, reference);
  // What the facets hold: 8 read; the collinear one and the sliver reaching 1e30 (its
  // cross product, about 6e30, is below 1e-12 of its longest edge squared, 1e60) dropped as
  // degenerate; the reversed repeat of face 4 merged, the same-winding repeat of face 1
  // dropped; the tetrahedron's 4 faces kept.
  EXPECT_EQ(plain.stats.triangles_read, 8u);
  EXPECT_EQ(plain.stats.degenerate_dropped, 2u);
  EXPECT_EQ(plain.stats.opposite_duplicates_merged, 1u);
  EXPECT_EQ(plain.stats.exact_duplicates_dropped, 1u);
  EXPECT_EQ(plain.stats.triangles_kept, 4u);
  EXPECT_FALSE(std::signbit(plain.mesh.vertices[0].x()));  // -0 read as +0, as assimp's path
}

TEST(BinaryStl, ManyChunksGiveWhatAssimpGives) {
  // More facets than one read chunk (4096), sharing vertices across chunk boundaries.
  std::vector<Facet> strip;
  for (int i = 0; i < 9000; ++i) {
    const float x = static_cast<float>(i) * 0.5f, y = static_cast<float>(i % 7) * 0.25f;
    strip.push_back({x, y, 0, x + 0.5f, y, 0, x, y + 1, 1});
  }
  const fs::path file = Write("strip.STL", strip);
  EXPECT_EQ(PlainBinaryStlCount(file), 9000u);
  ExpectSame(LoadMeshFile(file), LoadMeshFileThroughAssimp(file));
}

// Read in this process, not in a killable child: the loading's stop (the command's deadline
// or Ctrl-C, given through IsolationStop as for every isolated reader) ends the read.
TEST(BinaryStl, AReachedStopEndsTheRead) {
  const fs::path file = Write("stopped.stl", Tricky());
  std::atomic<bool> interrupt{true};
  const IsolationStop stop(StopSignal(&interrupt, std::nullopt));
  std::size_t given = 0;
  EXPECT_THROW(ReadPlainBinaryStl(file, [&](const Facet&) { ++given; }), StopRequested);
  EXPECT_EQ(given, 0u);
  interrupt = false;
  EXPECT_TRUE(ReadPlainBinaryStl(file, [&](const Facet&) { ++given; }));
  EXPECT_EQ(given, 8u);
}

TEST(BinaryStl, LeavesEveryOtherFileToAssimp) {
  EXPECT_EQ(PlainBinaryStlCount(Write("long.stl", Tricky(), 3)), 0u);  // not 84 + 50 n bytes
  EXPECT_EQ(PlainBinaryStlCount(Write("empty.stl", {})), 0u);          // n = 0
  EXPECT_EQ(PlainBinaryStlCount(Write("named.obj", Tricky())), 0u);     // another extension
  EXPECT_EQ(PlainBinaryStlCount(Dir() / "absent.stl"), 0u);
  // A non-finite corner: refused here, so assimp's path gives its error naming the vertex.
  std::vector<Facet> bad = Tricky();
  bad[3][4] = std::numeric_limits<float>::quiet_NaN();
  const fs::path nan = Write("nan.stl", bad);
  EXPECT_EQ(PlainBinaryStlCount(nan), 8u);
  EXPECT_FALSE(ReadPlainBinaryStl(nan, [](const Facet&) {}));
  try {
    LoadMeshFile(nan);
    ADD_FAILURE() << "a NaN corner was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite vertex coordinate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nudge

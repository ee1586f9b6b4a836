// Tests of what crosses the pipe from the isolated mesh reader
// (core/scene/mesh_serialisation.cpp): a round trip gives back every count and array, and
// an answer of the wrong length is refused.

#include "core/scene/mesh_serialisation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace nudge {
namespace {

LoadedMesh Sample() {
  LoadedMesh m;
  m.mesh.vertices = {{0, 0, 0}, {1, -0.0, 2.5}, {0, 1, std::numeric_limits<double>::denorm_min()}};
  m.mesh.triangles = {{0, 1, 2}};
  m.mesh.reversed_copies = {{0, 2, 1}};
  // faces, triangles read, points or lines, degenerate, reversed copies, exact copies, kept
  m.stats = MeshLoadStats{7, 6, 1, 2, 1, 2, 1};
  return m;
}

TEST(MeshSerialisation, RoundTripGivesBackEveryCountAndArray) {
  const LoadedMesh in = Sample();
  const LoadedMesh out = DeserialiseMesh(SerialiseMesh(in));
  EXPECT_EQ(out.mesh.vertices, in.mesh.vertices);
  EXPECT_TRUE(std::signbit(out.mesh.vertices[1].y()));
  EXPECT_EQ(out.mesh.triangles, in.mesh.triangles);
  EXPECT_EQ(out.mesh.reversed_copies, in.mesh.reversed_copies);
  const auto counts = [](const MeshLoadStats& s) {
    return std::vector<std::size_t>{s.faces_in_file, s.triangles_read, s.non_triangle_primitives,
                                    s.degenerate_dropped, s.opposite_duplicates_merged,
                                    s.exact_duplicates_dropped, s.triangles_kept};
  };
  EXPECT_EQ(counts(out.stats), (std::vector<std::size_t>{7, 6, 1, 2, 1, 2, 1}));
}

TEST(MeshSerialisation, EmptyMeshRoundTrips) {
  const LoadedMesh out = DeserialiseMesh(SerialiseMesh(LoadedMesh{}));
  EXPECT_TRUE(out.mesh.vertices.empty());
  EXPECT_TRUE(out.mesh.triangles.empty());
  EXPECT_TRUE(out.mesh.reversed_copies.empty());
}

TEST(MeshSerialisation, AnswerOfTheWrongLengthIsRefused) {
  const std::string bytes = SerialiseMesh(Sample());
  EXPECT_THROW(DeserialiseMesh(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(DeserialiseMesh(bytes + "x"), std::runtime_error);
  EXPECT_THROW(DeserialiseMesh(""), std::runtime_error);
}

TEST(MeshSerialisation, PointRoundTrips) {
  const Eigen::Vector3d p(1.0 / 3.0, -2e300, 5e-324);
  EXPECT_EQ(DeserialisePoint(SerialisePoint(p)), p);
  EXPECT_THROW(DeserialisePoint("short"), std::runtime_error);
}

}  // namespace
}  // namespace nudge

#pragma once
// Closed, outward-facing triangle meshes of simple solids at a chosen resolution, and a
// binary STL writer: the parts of the generated benchmark assembly
// (tools/bench/benchmark_assembly.h). Every mesh has each edge shared by exactly two
// triangles in opposite directions (vertices on shared edges are computed by one formula,
// so they are equal bit for bit and weld).

#include <cstddef>
#include <filesystem>

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace nudge::bench {

/// A UV sphere about the origin: 2 (rings - 1) segments triangles (rings >= 2, segments >= 3).
TriangleMesh SphereMesh(double radius, int rings, int segments);
/// A cylinder along z from 0 to `height`: 2 segments (stacks + 1) triangles (fans at the
/// caps; stacks >= 1, segments >= 3).
TriangleMesh CylinderMesh(double radius, double height, int segments, int stacks);
/// A torus about the z axis (major radius > minor radius): 2 u v triangles (u, v >= 3).
TriangleMesh TorusMesh(double major, double minor, int u, int v);
/// A box from 0 to `size`, each face an n x n grid: 12 n^2 triangles (n >= 1).
TriangleMesh BoxMesh(const Eigen::Vector3d& size, int n);

/// Writes `mesh` as binary STL (float corners, normals left zero); false when the file
/// cannot be written.
bool WriteBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& file);

}  // namespace nudge::bench

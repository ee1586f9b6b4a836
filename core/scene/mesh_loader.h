#pragma once
// Reads meshes through assimp, as the scene format specifies (../shared/SCENE-FORMAT.md,
// "Meshes"): node hierarchy flattened with node transforms, a COLLADA Z_UP turned into
// assimp's Y-up frame, no unit metadata applied (assimp's COLLADA unit factor in the root
// node is undone), point and line primitives ignored, degenerate triangles dropped and
// counted, triangles repeating another with the opposite winding merged.
//
// Details of LoadMeshFile (core/scene/mesh_loader.cpp documents the reasons; the merging,
// degenerate and duplicate triangles are core/scene/mesh_cleanup.h's):
// - Before assimp reads a file, its raw structure is checked (core/scene/mesh_file_checks.h): an
//   STL, OFF, PLY or COLLADA file damaged in a way assimp would read silently, or report
//   obscurely, is an InputError naming the file and line. A path that is a symbolic link
//   loop, or a link to nothing, is an InputError saying so.
// - Every vertex coordinate is checked for finiteness right after assimp's import (before
//   any post-processing step can merge or drop vertices) and again after the node
//   transforms are applied; a non-finite one is an InputError naming file, mesh, face and
//   vertex.
// - Vertices are merged by exact equality of their transformed double coordinates
//   (-0 == +0); only vertices that kept triangles use are returned.
// - A triangle is degenerate when two of its corners are the same merged vertex or
//   |(b - a) x (c - a)| <= 1e-12 * (longest edge)^2 (zero area up to double rounding).
// - Two triangles on the same three merged vertices are duplicates: the first one read is
//   kept; a later one with the opposite winding counts as opposite_duplicates_merged (the
//   first such one is set aside in TriangleMesh::reversed_copies), one with the same
//   winding as exact_duplicates_dropped.
// - A node transform with negative determinant (a mirror) swaps two corners of its
//   triangles, so closed meshes keep their outward orientation.
// - assimp runs in a child process (core/util/isolated_call.h, unless isolation is off): a file
//   that crashes it, or keeps it reading for over 60 s plus 2 s per MB, is an InputError
//   naming the file, and nudge goes on.

#include <cstddef>
#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace nudge {

/// What reading one mesh file found, for the log and `nudge check`.
struct MeshLoadStats {
  /// Every face assimp read, of any primitive type, counted once per node that
  /// instances its mesh; a polygon counts as one face.
  std::size_t faces_in_file = 0;
  std::size_t triangles_read = 0;           ///< triangles (polygons triangulated) before cleaning
  std::size_t non_triangle_primitives = 0;  ///< points and lines, ignored for geometry
  std::size_t degenerate_dropped = 0;       ///< zero-area triangles removed
  std::size_t opposite_duplicates_merged = 0;  ///< triangles repeating another, reversed
  std::size_t exact_duplicates_dropped = 0;    ///< triangles repeating another, same winding
  std::size_t triangles_kept = 0;

  MeshLoadStats& operator+=(const MeshLoadStats& other);
};

struct LoadedMesh {
  TriangleMesh mesh;
  MeshLoadStats stats;
};

/// Reads one mesh file. Throws InputError naming the file when it cannot be read (or
/// crashes the reader), holds no triangle after cleaning, or has a non-finite coordinate.
/// A plain binary STL (core/scene/binary_stl.h) is read without assimp, to the same mesh
/// and counts.
LoadedMesh LoadMeshFile(const std::filesystem::path& file);

/// LoadMeshFile always through assimp (the reference the plain binary STL reader is
/// tested against).
LoadedMesh LoadMeshFileThroughAssimp(const std::filesystem::path& file);

/// The robot reference point of OMPL.app's convention: the mean of all vertices of the
/// file as assimp imports it with aiProcess_GenNormals | Triangulate |
/// JoinIdenticalVertices | SortByPType | OptimizeGraph (line primitives' vertices
/// included), in the same frame LoadMeshFile returns.
Eigen::Vector3d OmplAppReferencePoint(const std::filesystem::path& file);

}  // namespace nudge

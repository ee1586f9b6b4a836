#pragma once
// The generated big assembly of `nudge-bench load` (issue 21): a gearbox-like housing (a
// floor and four walls) holding a grid of shafts, bearings, gear rings and blocks, bolts
// along the walls' rims that all share one mesh, and a dipstick (the robot) standing in a
// gap of the grid under a clip (active, with the play to be pushed aside) that keeps it
// from being pulled straight up. Two neighbours of the gap and two far corner parts are
// active too (play 1), so that a run shows which parts the depth pass decomposes.
//
// The layout is a list of primitive solids with poses (no mesh in it), so that another
// writer (a STEP variant, say) can build the same assembly; WriteAssemblyMeshes writes it
// as binary STL files and a scene.yaml. Every part but the bolts has a mesh of its own
// (sizes differ), about target_triangles / grid parts triangles each.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::bench {

enum class Solid { kSphere, kCylinder, kTorus, kBox };

/// A solid in its own frame (tools/bench/primitive_meshes.h): sphere (radius = size.x,
/// about the origin), cylinder (radius x, height y, along z from 0), torus (major x, minor
/// y, about z), box (size, from the origin). `resolution` as those functions take it.
struct PrimitiveShape {
  Solid solid = Solid::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  int resolution[2] = {1, 1};
};

struct AssemblyPart {
  std::string name;
  std::string mesh;  ///< file stem: parts with equal stems have equal shapes (one file)
  PrimitiveShape shape;
  Pose pose;
  double play = 0.0;
};

struct AssemblyLayout {
  AssemblyPart robot;  ///< its pose is the start
  Pose robot_goal;
  std::vector<AssemblyPart> parts;
};

/// A layout of `parts` parts (at least 180: 16 x 10 grid cells less the gap, 5 housing
/// parts, the clip, the rest bolts) with about `target_triangles` triangles in all.
AssemblyLayout GearboxLayout(std::size_t target_triangles, std::size_t parts);

TriangleMesh ShapeMesh(const PrimitiveShape& shape);

struct WrittenAssembly {
  std::filesystem::path scene;
  std::size_t parts = 0;
  std::size_t triangles = 0;         ///< of every part and the robot, as placed
  std::size_t unique_triangles = 0;  ///< of the distinct mesh files
  std::size_t files = 0;
};

/// Writes `dir`/scene.yaml and `dir`/meshes/<mesh>.stl; throws std::runtime_error when a
/// file cannot be written.
WrittenAssembly WriteAssemblyMeshes(const AssemblyLayout& layout, const std::filesystem::path& dir);

}  // namespace nudge::bench

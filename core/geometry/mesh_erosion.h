#pragma once
// A thinner copy of a mesh, for the relaxed searches of core/plan/relaxation.h: every
// vertex moved inwards, against its outward normal, by a distance. A robot eroded by d
// clears every part by about d more than the robot itself, so a narrow passage of the
// scene is wider for it (Bayazit, Xie and Amato's iterative relaxation of constraints,
// IROS 2005, shrink the robot the same way).
//
// How: vertices welded by exact position; the triangles (reversed copies left out) oriented
// consistently across every edge that two of them share, each edge-connected group wound
// so that its signed volume (about the mesh's box centre) is positive (outward normals for
// a closed shell, and for a nearly closed one such as a tube with open ends); each vertex
// moved by `distance` against the mean of its triangles' unit normals weighted by their
// angles at it (a box's corner moves along its diagonal, however its faces are cut into
// triangles). The result is a guide, never the geometry a path is verified on: where a
// feature is thinner than 2 d it turns inside out, and at a sharp edge the offset is not
// exact; a sheet (no volume) is moved to one side. Triangles, their order and the reversed
// copies are kept as they are.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace nudge {

/// A mesh's inward vertex directions and 2 V / A, computed once for erosions by several
/// distances (the relaxation's rungs, core/plan/relaxation.h). It keeps its own copy of the
/// mesh, so the caller's may go.
class MeshEroder {
 public:
  explicit MeshEroder(const TriangleMesh& mesh);
  /// The mesh with every vertex moved `distance` (>= 0, scene units) inwards, as above.
  TriangleMesh Eroded(double distance) const;
  /// As TwiceVolumeOverArea below.
  double TwiceVolumeOverArea() const { return twice_volume_over_area_; }

 private:
  TriangleMesh mesh_;
  std::vector<Eigen::Vector3d> inward_;  ///< per vertex of the mesh: unit, or zero
  double twice_volume_over_area_ = 0.0;
};

/// The mesh with every vertex moved `distance` (>= 0, scene units) inwards, as above.
TriangleMesh ErodeMesh(const TriangleMesh& mesh, double distance);

/// 2 V / A, V the volume of the edge-connected groups of the mesh's triangles (oriented as
/// above, |V| summed) and A their area: a tube's radius, a plate's thickness, 2/3 of a
/// ball's radius; the size of the mesh's thinnest features, roughly. 0 without area.
double TwiceVolumeOverArea(const TriangleMesh& mesh);

}  // namespace nudge

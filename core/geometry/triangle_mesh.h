#pragma once
// A triangle soup in a part's local frame: the geometry nudge plans with.
// Open, non-manifold, duplicated or disconnected triangles are all allowed.
//
// A triangle that repeats another with the opposite winding is set aside in
// reversed_copies by the mesh loader rather than dropped: surfaces need one copy, but two
// closed shells touching along a face (a part exported as a union of bodies) each hold one
// of the two, and the shell analysis (core/geometry/mesh_closure.h) needs both to keep each shell
// closed.

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace nudge {

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  bool Empty() const { return (min.array() > max.array()).any(); }
  void Extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Extend(const Aabb& other) {
    if (other.Empty()) return;
    Extend(other.min);
    Extend(other.max);
  }
  Eigen::Vector3d Size() const { return Empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min); }
  Eigen::Vector3d Centre() const { return 0.5 * (min + max); }
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Triangles on the same three vertices as one of `triangles`, wound the other way; not
  /// surface geometry of their own (Bounds, TriangleCount and the renderer ignore them).
  std::vector<std::array<std::uint32_t, 3>> reversed_copies;

  std::size_t TriangleCount() const { return triangles.size(); }
  bool Empty() const { return triangles.empty(); }
  /// Box of the vertices that triangles use.
  Aabb Bounds() const;
  /// Largest distance from the local origin to a vertex: the radius of the ball about the
  /// origin (the part's reference point) that holds the whole mesh.
  double RadiusAbout(const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) const;
  /// Appends another mesh (its vertices renumbered, reversed copies too): joins a mesh list
  /// into one part.
  void Append(const TriangleMesh& other);
  /// Multiplies every vertex coordinate, per axis (the scene format's `scale`).
  void Scale(const Eigen::Vector3d& factors);
  /// Moves every vertex by -origin: expresses the mesh relative to a new reference point.
  void Recentre(const Eigen::Vector3d& origin);
};

}  // namespace nudge

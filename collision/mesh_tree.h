#pragma once
// A body's triangles in its local frame with a bounding-volume tree over them, built once
// and shared read-only by every checker cloned from the first (collision/bullet_checker.h).
//
// The tree (leaves: the exact box of one triangle, no margin) is built like Bullet's btDbvt
// (top-down splits at the box centre, greedy bottom-up merges in ranges of at most 128
// triangles) but in O(n log n): btDbvt's incremental inserts and cubic bottom-up merges
// took 25 s for a million triangles. It is stored as a flat array in depth-first order for
// traversal: node i's first child is i + 1, its second `second_child`. A subtree of at
// most kLeafTriangles triangles is one leaf holding them (contiguous in Triangles(), which
// are ordered by leaf): a node is 136 bytes (one box: the axis-aligned one is not kept
// beside the oriented one), so one leaf per triangle would cost 272 bytes per triangle.
// Triangles repeated with either winding
// (SketchUp exports hold every triangle twice; TriangleMesh::reversed_copies) are kept
// once; zero-area ones are dropped. Every copy still counts for the shells
// (core/geometry/mesh_closure.h): each kept triangle knows the closed shells its copies belong to,
// at most two (one per winding), for the per-shell containment test.
// Vertices are welded by exact position. Each node also gets an oriented box (principal
// axes of its triangles' corners, or a leaf triangle's own frame) where that is smaller
// than its axis-aligned box: tighter trees for bodies that are not axis-aligned.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/mesh_closure.h"
#include "core/space/stop_condition.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::collision {

struct TreeNode {
  /// The node's box (it holds every corner of the node's triangles): oriented (axes =
  /// columns, local frame) when that is smaller than the axis-aligned box, else the
  /// axis-aligned box (aligned = true, axes the identity).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d box_centre;
  Eigen::Vector3d box_half;
  bool aligned = true;
  std::int32_t second_child = -1;  ///< internal node: index of the second child
  /// Leaf: its first triangle, an index into MeshTree::Triangles(); -1 when internal.
  std::int32_t triangle = -1;
  std::int32_t count = 0;          ///< leaf: its triangles, [triangle, triangle + count)
  bool Leaf() const { return triangle >= 0; }
};

/// At most this many triangles in a leaf (fewer where the bottom-up merge pairs a
/// subtree of more with another).
constexpr std::int32_t kLeafTriangles = 4;

class MeshTree {
 public:
  /// `stop` is polled while welding, building and fitting the boxes (a mesh of a million
  /// triangles takes seconds): StopRequested is thrown once it is reached.
  explicit MeshTree(const TriangleMesh& mesh, bool oriented_boxes = true, const StopSignal& stop = {});

  const std::vector<TreeNode>& Nodes() const { return nodes_; }
  const TreeNode& Root() const { return nodes_.front(); }
  /// The axis-aligned box of all triangles (local frame): centre and half extents.
  const Eigen::Vector3d& RootCentre() const { return root_centre_; }
  const Eigen::Vector3d& RootHalf() const { return root_half_; }
  /// Welded vertices.
  const std::vector<Eigen::Vector3d>& Vertices() const { return vertices_; }
  /// Triangles as indices into Vertices().
  const std::vector<std::array<std::uint32_t, 3>>& Triangles() const { return triangles_; }
  /// Corner k of triangle t.
  const Eigen::Vector3d& Corner(std::size_t t, int k) const { return vertices_[triangles_[t][k]]; }
  std::size_t TriangleCount() const { return triangles_.size(); }
  std::size_t DuplicatesRemoved() const { return duplicates_removed_; }
  std::size_t DegeneratesRemoved() const { return degenerates_removed_; }
  /// The shells of the mesh (shell_of is not kept: the tree stores what it needs).
  const MeshClosure& Closure() const { return closure_; }
  /// Every shell closed.
  bool Closed() const { return closure_.closed; }
  /// Some shell closed: there is a volume a body can lie inside.
  bool Solid() const { return closure_.closed_shells > 0; }
  /// One vertex index per connected component (triangles connected through vertices).
  const std::vector<std::uint32_t>& ComponentRepresentatives() const { return representatives_; }

  /// Whether p (local frame) lies inside one of the closed shells, by the parity of the
  /// ray crossings through each shell (open shells are ignored); rays that graze an edge or
  /// vertex of a closed shell are replaced by another direction. A point on a closed
  /// shell's surface counts as inside. False when no shell is closed.
  bool ContainsPoint(const Eigen::Vector3d& p) const;

 private:
  /// nodes_ from triangles_ (see the top of this file); reorders triangles_ and
  /// solid_shells_ by leaf.
  void BuildTree(const StopSignal& stop);
  void FitOrientedBoxes(const StopSignal& stop);
  /// The closed shells the ray p + s d, s > 0, crosses, one entry per crossing, in
  /// `crossed`; returns -1 when the ray grazes an edge, a vertex, or the plane of a closed
  /// shell's triangle, -2 when p lies on one, else 0.
  int CrossShells(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                  std::vector<std::uint32_t>& crossed) const;

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<TreeNode> nodes_;
  std::vector<std::uint32_t> representatives_;
  /// Per triangle: the closed shells its copies belong to (kNoShell where there is none).
  std::vector<std::array<std::uint32_t, 2>> solid_shells_;
  MeshClosure closure_;
  std::size_t duplicates_removed_ = 0;
  std::size_t degenerates_removed_ = 0;
  double scale_ = 1.0;  ///< size of the mesh, for relative tolerances
  Eigen::Vector3d root_centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d root_half_ = Eigen::Vector3d::Zero();
};

}  // namespace nudge::collision

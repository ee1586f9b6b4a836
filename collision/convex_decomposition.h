#pragma once
// An exact convex decomposition of a triangle soup for the penetration-depth post-pass
// (collision/depth_post_pass.h): convex pieces whose union is the solid the mesh bounds,
// from a solid-leaf BSP tree per shell (core/geometry/mesh_closure.h). How the pieces are
// cut, and why not Bullet's HACD: docs/algorithms.md, "Exact convex decomposition".
//
// Contract: for a closed, consistently oriented component without self-intersections the
// pieces tile the solid exactly (disjoint interiors, union = solid), so every piece lies in
// the part (a pairwise depth is a lower bound on the part's depth) and the pieces cover it
// (a translation clearing every piece clears the part). A convex component gives one piece;
// the pieces of overlapping components overlap, which is harmless. Open components
// (boundary edges, or edges not used once in each direction) have no inside: their
// triangles themselves are the pieces (surface semantics, as the collision checker uses for
// open meshes) and the component is counted in `open_components`. An inward-oriented
// closed component (negative volume) is flipped first.

#include <cstddef>
#include <vector>

#include "collision/penetration_depth.h"
#include "core/space/stop_condition.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::collision {

struct ConvexDecomposition {
  std::vector<ConvexPolytope> pieces;  ///< in the mesh's frame
  std::vector<double> volumes;         ///< of each piece (0 for triangles of open components)
  std::size_t components = 0;
  std::size_t open_components = 0;
  std::size_t flipped_components = 0;  ///< closed components that faced inward
  double solid_volume = 0.0;           ///< enclosed volume of the closed components
};

struct DecompositionOptions {
  /// Splitter candidates scored per node (fewer splits of other faces, then balance).
  int splitter_candidates = 24;
  /// Plane tolerance relative to the component's size.
  double relative_epsilon = 1e-10;
  /// Polled at every node of the splitting (a large mesh takes seconds): StopRequested is
  /// thrown once it is reached.
  StopSignal stop;
};

ConvexDecomposition DecomposeConvex(const TriangleMesh& mesh, const DecompositionOptions& options = {});

/// Whether p lies inside or on the piece (the core, within `tolerance`).
bool PieceContains(const ConvexPolytope& piece, const Eigen::Vector3d& p, double tolerance);

}  // namespace nudge::collision

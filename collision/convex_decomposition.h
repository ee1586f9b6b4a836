#pragma once
// An exact convex decomposition of a triangle soup for the penetration-depth post-pass
// (collision/depth_post_pass.h): convex pieces whose union is the solid the mesh bounds.
//
// Method: a solid-leaf BSP tree per component, the components being the mesh's shells
// (core/geometry/mesh_closure.h: solids touching along a face are two). The component's triangles are
// split recursively by the planes of their own faces; the cells on the back side of a
// splitter that no face is left in are inside the solid, and those cells (a box around
// the component cut by the planes on the way down) are the pieces. For a closed,
// consistently oriented component without self-intersections the inside cells tile the
// solid exactly (disjoint interiors, union = solid), so every piece lies in the part (a
// pairwise depth is a lower bound on the part's depth) and the pieces cover it (a
// translation clearing every piece clears the part). A convex component gives one piece.
// Components are decomposed separately (the pieces of overlapping components overlap,
// which is harmless: the union is still the part).
//
// Why not Bullet's HACD (libHACD-float64, Bullet extras): its pieces are convex hulls of
// clusters of surface triangles, which stick out of a non-convex part by up to the
// concavity it accepts (issue 3 measured them filling the narrow passages: up to 100 %
// false positives), so a depth against them is not a lower bound; and hulls of surface
// patches need not cover the interior of a thick part. HACD's Real is double in both
// builds (hacdVector.h: typedef double Real), so the float64 library would have matched;
// it is not linked.
//
// Open components (boundary edges, or edges not used once in each direction: the BSP
// needs a consistently oriented manifold) have no inside: their triangles themselves are
// the pieces (flat convex pieces: surface semantics, as the collision checker uses for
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

#pragma once
// Fewer triangles for display: vertex clustering (Rossignac and Borrel, "Multi-resolution 3D
// approximations for rendering complex scenes", 1993). A regular grid over the mesh's box
// merges every vertex of a cell into the cell's mean; triangles whose corners fall into
// fewer than three cells vanish, and repeats of one triangle are kept once. The shape keeps
// its size and place to within a cell's diagonal; small features and thin walls may close
// or open. For pictures and exports only: nudge plans and checks with the full mesh.

#include <cstddef>

#include "core/geometry/triangle_mesh.h"
#include "core/util/stop_signal.h"

namespace nudge::render {

struct ClusteredMesh {
  TriangleMesh mesh;
  double cell = 0.0;  ///< the grid's cell edge (0: the mesh was kept as it was)
};

/// `mesh` itself when it has at most `max_triangles` triangles; otherwise the finest grid
/// (cells per axis of the box's longest side, found by bisection) whose clustered mesh has
/// at most `max_triangles` (at least 1). Reversed copies are dropped; unused vertices too.
/// `stop` is polled every 65,536 vertices or triangles (a million-triangle mesh takes
/// seconds): once it is reached, StopRequested is thrown.
ClusteredMesh ClusterToTriangleCount(const TriangleMesh& mesh, std::size_t max_triangles,
                                     const StopSignal& stop = StopSignal());

}  // namespace nudge::render

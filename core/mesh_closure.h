#pragma once
// Whether a triangle soup encloses a volume, which decides its collision semantics: a
// closed mesh is a solid (a body wholly inside it touches it), an open one is only a
// surface. `nudge check` reports the open meshes.
//
// Vertices are welded by exact position first. A mesh is closed when every undirected edge
// is shared by an even number of triangles (the mod-2 boundary is empty), which is what
// makes "inside" well defined by ray parity; non-manifold edges shared by four triangles
// are allowed, T-junctions and holes make a mesh open. A triangle repeated with either
// winding (SketchUp exports) counts once.

#include <cstddef>

#include "core/triangle_mesh.h"

namespace nudge {

struct MeshClosure {
  bool closed = false;            ///< no boundary edge (and at least one triangle)
  std::size_t boundary_edges = 0; ///< edges shared by an odd number of triangles
  std::size_t edges = 0;          ///< distinct undirected edges after welding
  std::size_t components = 0;     ///< groups of triangles connected through shared vertices
};

MeshClosure AnalyseClosure(const TriangleMesh& mesh);

}  // namespace nudge

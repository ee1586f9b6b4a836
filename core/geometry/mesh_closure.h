#pragma once
// Whether a triangle soup encloses volumes, which decides its collision semantics: each
// closed shell is a solid (a body wholly inside it touches it), an open shell is only a
// surface. A mesh may hold both. `nudge check` reports the open ones.
//
// The analysis reads mesh.triangles and mesh.reversed_copies together, so that two closed
// shells touching along a face (a part exported as a union of bodies: the shared face
// appears once with each winding) stay two closed shells.
//
// - Vertices are welded by exact position; triangles with two equal corners or zero area
//   are left out; a triangle repeated with the same winding counts once.
// - Shells are the edge-connected components after pairing the triangles at every edge:
//   an edge used by two triangles pairs them (whatever their windings), unless the two are
//   the same triangle wound both ways (the rim of a sheet exported double-sided). At an
//   edge used by three or more, the triangles are taken in angular order around the edge
//   and each one is paired with its neighbour across the wedge behind it (opposite its
//   normal: the solid side), coincident faces being ordered so that each shell's own face
//   comes first; should exactly two be left over (windings inconsistent), those two pair.
// - A shell is closed when every edge of each of its triangles is paired: the mod-2
//   boundary is empty, so "inside" is well defined by the parity of ray crossings through
//   that shell. Non-manifold shells are allowed; T-junctions and holes make a shell open.
// - Shells made of the same triangles (every face twice with both windings, as SketchUp
//   exports a solid: an outward and an inward copy) count once.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/util/stop_signal.h"

namespace nudge {

inline constexpr std::uint32_t kNoShell = std::numeric_limits<std::uint32_t>::max();

struct MeshClosure {
  bool closed = false;            ///< every shell closed (and at least one triangle)
  std::size_t boundary_edges = 0; ///< distinct edges where some triangle found no partner
  std::size_t edges = 0;          ///< distinct undirected edges after welding
  std::size_t components = 0;     ///< groups of triangles connected through shared vertices
  std::size_t shells = 0;         ///< edge-connected components after pairing (see above)
  std::size_t closed_shells = 0;
  /// The shell of each triangle of mesh.triangles followed by mesh.reversed_copies;
  /// kNoShell for a degenerate one.
  std::vector<std::uint32_t> shell_of;
  std::vector<bool> shell_closed;  ///< per shell
};

/// Polls `stop` every 65536 triangles and edge uses and between the steps, and throws
/// StopRequested when it is reached (a million-triangle mesh takes about a second).
MeshClosure AnalyseClosure(const TriangleMesh& mesh, const StopSignal& stop = {});

}  // namespace nudge

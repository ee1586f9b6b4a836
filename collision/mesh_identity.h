#pragma once
// When two bodies' meshes are one: equal vertices, triangles and reversed copies, bit for
// bit (one file placed many times in an assembly). The structures built from a mesh alone
// (collision/scene_geometry.h's trees, collision/depth_post_pass.h's convex pieces) are
// then built once and shared.

#include <cstddef>

#include "core/geometry/triangle_mesh.h"

namespace nudge::collision {

/// FNV-1a over the 4-byte words of the mesh's arrays: equal meshes hash equal (-0 and +0
/// may not, which only costs a second build).
std::size_t MeshHash(const TriangleMesh& mesh);

/// Whether the two meshes hold the same arrays.
bool SameMesh(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace nudge::collision

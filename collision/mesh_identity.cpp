#include "collision/mesh_identity.h"

#include <cstdint>
#include <cstring>

namespace nudge::collision {

std::size_t MeshHash(const TriangleMesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;
  const auto add = [&h](const void* data, std::size_t bytes) {  // bytes: a multiple of 4
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i + 4 <= bytes; i += 4) {
      std::uint32_t word;
      std::memcpy(&word, p + i, 4);
      h = (h ^ word) * 1099511628211ull;
    }
  };
  const std::uint64_t sizes[3] = {mesh.vertices.size(), mesh.triangles.size(), mesh.reversed_copies.size()};
  add(sizes, sizeof sizes);
  add(mesh.vertices.data(), mesh.vertices.size() * sizeof(Eigen::Vector3d));
  add(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
  add(mesh.reversed_copies.data(), mesh.reversed_copies.size() * sizeof(mesh.reversed_copies[0]));
  return static_cast<std::size_t>(h);
}

bool SameMesh(const TriangleMesh& a, const TriangleMesh& b) {
  return a.vertices == b.vertices && a.triangles == b.triangles && a.reversed_copies == b.reversed_copies;
}

}  // namespace nudge::collision

#include "core/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>

namespace nudge {

Aabb TriangleMesh::Bounds() const {
  Aabb box;
  for (const auto& t : triangles)
    for (std::uint32_t i : t) box.Extend(vertices[i]);
  return box;
}

double TriangleMesh::RadiusAbout(const Eigen::Vector3d& centre) const {
  double r2 = 0.0;
  for (const auto& t : triangles)
    for (std::uint32_t i : t) r2 = std::max(r2, (vertices[i] - centre).squaredNorm());
  return std::sqrt(r2);
}

void TriangleMesh::Append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  for (const auto& t : other.reversed_copies)
    reversed_copies.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void TriangleMesh::Scale(const Eigen::Vector3d& factors) {
  for (auto& v : vertices) v = v.cwiseProduct(factors);
  // A mirroring scale (odd number of negative factors) flips every winding; keep the
  // outward orientation of closed meshes by swapping two corners.
  if (factors.prod() < 0.0) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
    for (auto& t : reversed_copies) std::swap(t[1], t[2]);
  }
}

void TriangleMesh::Recentre(const Eigen::Vector3d& origin) {
  for (auto& v : vertices) v -= origin;
}

}  // namespace nudge

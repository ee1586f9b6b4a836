#include "core/mesh_closure.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace nudge {
namespace {

std::vector<std::uint32_t> WeldByPosition(const TriangleMesh& mesh) {
  std::map<std::array<double, 3>, std::uint32_t> first;
  std::vector<std::uint32_t> weld(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const auto [it, inserted] = first.emplace(std::array<double, 3>{v.x(), v.y(), v.z()},
                                              static_cast<std::uint32_t>(i));
    weld[i] = it->second;
  }
  return weld;
}

std::uint32_t Find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

MeshClosure AnalyseClosure(const TriangleMesh& mesh) {
  MeshClosure out;
  if (mesh.triangles.empty()) return out;
  const std::vector<std::uint32_t> weld = WeldByPosition(mesh);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * mesh.triangles.size());
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> used(mesh.vertices.size(), false);
  // A triangle repeated (with either winding) counts once, as the collision layer keeps it.
  std::vector<std::array<std::uint32_t, 3>> unique;
  unique.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    std::array<std::uint32_t, 3> key{weld[t[0]], weld[t[1]], weld[t[2]]};
    std::sort(key.begin(), key.end());
    unique.push_back(key);
  }
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  for (const auto& w : unique) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = w[e], b = w[(e + 1) % 3];
      if (a == b) continue;  // degenerate edge of a degenerate triangle
      edges.emplace_back(std::min(a, b), std::max(a, b));
      const std::uint32_t ra = Find(parent, a), rb = Find(parent, b);
      if (ra != rb) parent[ra] = rb;
    }
    for (auto i : w) used[i] = true;
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    ++out.edges;
    if ((j - i) % 2 == 1) ++out.boundary_edges;
    i = j;
  }
  for (std::size_t i = 0; i < parent.size(); ++i)
    if (used[i] && Find(parent, static_cast<std::uint32_t>(i)) == i) ++out.components;
  out.closed = out.boundary_edges == 0;
  return out;
}

}  // namespace nudge

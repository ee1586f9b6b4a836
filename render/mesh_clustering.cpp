#include "render/mesh_clustering.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace nudge::render {
namespace {

struct Cluster {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  std::uint32_t index = 0;
};

/// Throws StopRequested once `stop` is reached, asked every 65,536th `i`.
void PollClusteringStop(std::size_t i, const StopSignal& stop) {
  if ((i & 0xffff) == 0xffff) stop.ThrowIfStopped();
}

/// The mesh on a grid of `cells` cells along the box's longest side.
ClusteredMesh Clustered(const TriangleMesh& mesh, const Aabb& box, int cells, const StopSignal& stop) {
  const double extent = std::max(box.Size().maxCoeff(), 1e-300);
  const double cell = extent / cells;
  const auto key_of = [&](const Eigen::Vector3d& v) {
    const auto axis = [&](int a) {
      return static_cast<std::uint64_t>(std::clamp(std::floor((v[a] - box.min[a]) / cell), 0.0, 2097151.0));
    };
    return axis(0) | axis(1) << 21 | axis(2) << 42;
  };
  std::unordered_map<std::uint64_t, Cluster> clusters;
  std::vector<std::uint64_t> vertex_key(mesh.vertices.size(), 0);
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t) used[v] = true;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    PollClusteringStop(v, stop);
    if (!used[v]) continue;
    vertex_key[v] = key_of(mesh.vertices[v]);
    Cluster& c = clusters[vertex_key[v]];
    c.sum += mesh.vertices[v];
    ++c.count;
  }
  ClusteredMesh out;
  out.cell = cell;
  for (auto& [key, c] : clusters) {
    c.index = static_cast<std::uint32_t>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(c.sum / c.count);
  }
  std::vector<std::array<std::uint32_t, 3>> sorted;  // to drop repeats, whatever their winding
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    PollClusteringStop(i, stop);
    const auto& t = mesh.triangles[i];
    const std::array<std::uint32_t, 3> m = {clusters[vertex_key[t[0]]].index, clusters[vertex_key[t[1]]].index,
                                            clusters[vertex_key[t[2]]].index};
    if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
    out.mesh.triangles.push_back(m);
  }
  std::vector<std::size_t> order(out.mesh.triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto canonical = [&](std::size_t i) {
    std::array<std::uint32_t, 3> t = out.mesh.triangles[i];
    std::sort(t.begin(), t.end());
    return t;
  };
  // The sort of a million triangles takes a good part of a second: asked inside it too
  // (a comparison that throws leaves `order` unspecified, and it is dropped).
  std::size_t comparisons = 0;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    PollClusteringStop(comparisons++, stop);
    const auto ca = canonical(a), cb = canonical(b);
    return ca != cb ? ca < cb : a < b;
  });
  std::vector<bool> keep(order.size(), true);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (canonical(order[k]) == canonical(order[k - 1])) keep[order[k]] = false;
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) kept.push_back(out.mesh.triangles[i]);
  out.mesh.triangles = std::move(kept);
  return out;
}

}  // namespace

ClusteredMesh ClusterToTriangleCount(const TriangleMesh& mesh, std::size_t max_triangles,
                                     const StopSignal& stop) {
  if (mesh.TriangleCount() <= max_triangles) return {mesh, 0.0};
  max_triangles = std::max<std::size_t>(max_triangles, 1);
  const Aabb box = mesh.Bounds();
  // The finest grid that fits, to within 5 % of its cell count: doubling from 8 cells until
  // a grid is too fine, then bisection (one cell per axis leaves nothing, which fits).
  int low = 1, high = 8;
  ClusteredMesh best = Clustered(mesh, box, low, stop);
  for (;;) {
    ClusteredMesh m = Clustered(mesh, box, high, stop);
    if (m.mesh.TriangleCount() > max_triangles) break;
    low = high;
    best = std::move(m);
    if (high >= (1 << 20)) return best;  // only repeated triangles were too many
    high *= 2;
  }
  while (high - low > std::max(1, low / 20)) {
    const int mid = low + (high - low) / 2;
    ClusteredMesh m = Clustered(mesh, box, mid, stop);
    if (m.mesh.TriangleCount() <= max_triangles) {
      low = mid;
      best = std::move(m);
    } else {
      high = mid;
    }
  }
  return best;
}

}  // namespace nudge::render

#include "core/geometry/mesh_erosion.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/vertex_weld.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

using Tri = std::array<std::uint32_t, 3>;

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

bool HasDirectedEdge(const Tri& t, std::uint32_t a, std::uint32_t b) {
  for (int i = 0; i < 3; ++i)
    if (t[i] == a && t[(i + 1) % 3] == b) return true;
  return false;
}

/// The mesh's triangles on welded vertices, oriented as mesh_erosion.h says, and their
/// groups' volumes and areas.
struct OrientedMesh {
  std::vector<Eigen::Vector3d> points;  ///< welded
  std::vector<std::uint32_t> weld;      ///< of each mesh vertex, an index into points
  std::vector<Tri> triangles;           ///< on points; degenerate ones left out
  double volume = 0.0;                  ///< sum of |V| of the groups
  double area = 0.0;
};

/// The signed volume of the tetrahedron of t and `centre`: summed over a closed shell, its
/// volume wherever `centre` is; over a nearly closed one, taken about its box's centre so that
/// the sign does not depend on where the mesh's origin lies.
double SignedVolume(const std::vector<Eigen::Vector3d>& p, const Tri& t, const Eigen::Vector3d& centre) {
  return (p[t[0]] - centre).dot((p[t[1]] - centre).cross(p[t[2]] - centre)) / 6.0;
}

OrientedMesh Orient(const TriangleMesh& mesh) {
  OrientedMesh o;
  WeldByPosition(mesh.vertices, o.weld, &o.points);
  for (const Tri& t : mesh.triangles) {
    const Tri w{o.weld[t[0]], o.weld[t[1]], o.weld[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    o.triangles.push_back(w);
  }
  const std::size_t n = o.triangles.size();
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edges;
  edges.reserve(3 * n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) edges[EdgeKey(o.triangles[i][k], o.triangles[i][(k + 1) % 3])].push_back(i);
  std::vector<std::uint32_t> group(n, UINT32_MAX);
  std::vector<double> volumes;
  std::vector<std::uint32_t> queue;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (group[seed] != UINT32_MAX) continue;
    const auto g = static_cast<std::uint32_t>(volumes.size());
    volumes.push_back(0.0);
    group[seed] = g;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Tri t = o.triangles[queue[head]];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        const std::vector<std::uint32_t>& users = edges[EdgeKey(a, b)];
        if (users.size() != 2) continue;  // open or non-manifold: no orientation crosses it
        const std::uint32_t other = users[0] == queue[head] ? users[1] : users[0];
        if (group[other] != UINT32_MAX) continue;
        Tri& u = o.triangles[other];
        if (HasDirectedEdge(u, a, b)) std::swap(u[1], u[2]);  // a shared edge runs both ways
        group[other] = g;
        queue.push_back(other);
      }
    }
  }
  Aabb box;
  for (const Tri& t : o.triangles)
    for (const std::uint32_t v : t) box.Extend(o.points[v]);
  const Eigen::Vector3d centre = box.Empty() ? Eigen::Vector3d::Zero() : box.Centre();
  for (std::uint32_t i = 0; i < n; ++i) volumes[group[i]] += SignedVolume(o.points, o.triangles[i], centre);
  for (std::uint32_t i = 0; i < n; ++i) {
    Tri& t = o.triangles[i];
    if (volumes[group[i]] < 0.0) std::swap(t[1], t[2]);
    o.area += 0.5 * (o.points[t[1]] - o.points[t[0]]).cross(o.points[t[2]] - o.points[t[0]]).norm();
  }
  for (const double v : volumes) o.volume += std::abs(v);
  return o;
}

double TwiceVolumeOverAreaOf(const OrientedMesh& o) { return o.area > 0.0 ? 2.0 * o.volume / o.area : 0.0; }

}  // namespace

MeshEroder::MeshEroder(const TriangleMesh& mesh) : mesh_(mesh) {
  const OrientedMesh o = Orient(mesh);
  twice_volume_over_area_ = TwiceVolumeOverAreaOf(o);
  std::vector<Eigen::Vector3d> normals(o.points.size(), Eigen::Vector3d::Zero());
  // Each triangle's unit normal weighted by its angle at the vertex (Thuermer and Wuethrich,
  // 1998): how a face is cut into triangles does not change the vertex normal.
  for (const Tri& t : o.triangles) {
    const Eigen::Vector3d n = (o.points[t[1]] - o.points[t[0]]).cross(o.points[t[2]] - o.points[t[0]]);
    const double length = n.norm();
    if (length == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = o.points[t[k]];
      const Eigen::Vector3d a = o.points[t[(k + 1) % 3]] - p, b = o.points[t[(k + 2) % 3]] - p;
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      normals[t[k]] += angle * n / length;
    }
  }
  for (Eigen::Vector3d& n : normals) {
    const double length = n.norm();
    n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  inward_.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) inward_.push_back(-normals[o.weld[i]]);
}

TriangleMesh MeshEroder::Eroded(double distance) const {
  NUDGE_DEMAND(distance >= 0.0 && std::isfinite(distance), "MeshEroder::Eroded: distance must be finite and >= 0");
  TriangleMesh out = mesh_;
  if (distance == 0.0) return out;
  for (std::size_t i = 0; i < out.vertices.size(); ++i) out.vertices[i] += distance * inward_[i];
  return out;
}

TriangleMesh ErodeMesh(const TriangleMesh& mesh, double distance) {
  NUDGE_DEMAND(distance >= 0.0 && std::isfinite(distance), "ErodeMesh: distance must be finite and >= 0");
  if (distance == 0.0 || mesh.vertices.empty()) return mesh;
  return MeshEroder(mesh).Eroded(distance);
}

double TwiceVolumeOverArea(const TriangleMesh& mesh) { return TwiceVolumeOverAreaOf(Orient(mesh)); }

}  // namespace nudge

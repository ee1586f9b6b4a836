#include "core/geometry/mesh_closure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/vertex_weld.h"

namespace nudge {
namespace {

using Tri = std::array<std::uint32_t, 3>;

std::vector<std::uint32_t> FirstAtPosition(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> weld;
  WeldByPosition(mesh.vertices, weld);  // core/geometry/vertex_weld.h: a hash, not a map
  return weld;
}

std::uint32_t Find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void Unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  const std::uint32_t ra = Find(parent, a), rb = Find(parent, b);
  if (ra != rb) parent[ra] = rb;
}

/// Whether the winding of t is an odd permutation of its sorted corners.
bool OddWinding(const Tri& t) {
  // Rotate the smallest corner first (rotations keep the winding); then compare the rest.
  if (t[1] < t[0] && t[1] < t[2]) return t[0] < t[2];
  if (t[2] < t[0] && t[2] < t[1]) return t[1] < t[0];
  return t[2] < t[1];
}

/// One use of the undirected edge a-b (a < b) by a triangle; forward when the triangle's
/// winding runs from a to b.
struct EdgeUse {
  std::uint32_t a, b, triangle, third;
  bool forward;
};

/// Partners among the uses [begin, end) of one edge, as positions in that range (-1: none);
/// the rules are in the header. `partner` is the caller's, reused from edge to edge.
void PairUses(const std::vector<EdgeUse>& uses, std::size_t begin, std::size_t end,
              const std::vector<Eigen::Vector3d>& vertices, const std::vector<Tri>& keys,
              std::vector<int>& partner) {
  const std::size_t k = end - begin;
  partner.assign(k, -1);
  const auto same = [&](std::size_t i, std::size_t j) {
    return keys[uses[begin + i].triangle] == keys[uses[begin + j].triangle];
  };
  const auto pair = [&](std::size_t i, std::size_t j) {
    partner[i] = static_cast<int>(j);
    partner[j] = static_cast<int>(i);
  };
  if (k == 2) {
    if (!same(0, 1)) pair(0, 1);
    return;
  }
  if (k < 2) return;
  // Angles of the triangles' third corners about the edge, in the plane normal to it.
  const Eigen::Vector3d& pa = vertices[uses[begin].a];
  const Eigen::Vector3d u = (vertices[uses[begin].b] - pa).normalized();
  int axis = 0;
  u.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d e1 = (Eigen::Vector3d::Unit(axis) - u[axis] * u).normalized();
  const Eigen::Vector3d e2 = u.cross(e1);
  // A triangle running b -> a has its normal clockwise of it (about u): the solid behind it
  // lies counter-clockwise, so it opens a wedge that the next triangle counter-clockwise
  // closes. At equal angles (a face shared by two touching shells) the closing ones come
  // first, so each wedge is closed by its own shell's face.
  struct Ray {
    double angle;
    bool opens;
    std::uint32_t triangle;
    std::size_t use;
  };
  std::vector<Ray> rays;
  rays.reserve(k);
  for (std::size_t i = 0; i < k; ++i) {
    const EdgeUse& e = uses[begin + i];
    const Eigen::Vector3d r = vertices[e.third] - pa;
    rays.push_back({std::atan2(r.dot(e2), r.dot(e1)), !e.forward, e.triangle, i});
  }
  std::sort(rays.begin(), rays.end(), [](const Ray& x, const Ray& y) {
    return std::tie(x.angle, x.opens, x.triangle) < std::tie(y.angle, y.opens, y.triangle);
  });
  for (std::size_t i = 0; i < k; ++i) {
    const Ray& from = rays[i];
    const Ray& to = rays[(i + 1) % k];
    if (from.opens && !to.opens && partner[from.use] < 0 && partner[to.use] < 0 &&
        !same(from.use, to.use))
      pair(from.use, to.use);
  }
  std::vector<std::size_t> left;
  for (std::size_t i = 0; i < k; ++i)
    if (partner[i] < 0) left.push_back(i);
  if (left.size() == 2 && !same(left[0], left[1])) pair(left[0], left[1]);
}

}  // namespace

MeshClosure AnalyseClosure(const TriangleMesh& mesh, const StopSignal& stop) {
  const auto poll = [&stop](std::size_t i) {
    if ((i & 0xffff) == 0) stop.ThrowIfStopped();
  };
  MeshClosure out;
  const std::size_t n = mesh.triangles.size() + mesh.reversed_copies.size();
  out.shell_of.assign(n, kNoShell);
  if (n == 0) return out;
  const std::vector<std::uint32_t> weld = FirstAtPosition(mesh);
  std::vector<Tri> tris(n), keys(n);
  stop.ThrowIfStopped();
  for (std::size_t i = 0; i < n; ++i) {
    poll(i);
    const Tri& t = i < mesh.triangles.size() ? mesh.triangles[i]
                                              : mesh.reversed_copies[i - mesh.triangles.size()];
    tris[i] = {weld[t[0]], weld[t[1]], weld[t[2]]};
    keys[i] = tris[i];
    std::sort(keys[i].begin(), keys[i].end());
  }

  // live[i]: the triangle i stands for (itself, or the first one with its corners and
  // winding), kNoShell when it is degenerate.
  std::vector<std::uint32_t> live(n, kNoShell);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Tri& w = keys[i];
    const Eigen::Vector3d& a = mesh.vertices[w[0]];
    if (w[0] == w[1] || w[1] == w[2] ||
        (mesh.vertices[w[1]] - a).cross(mesh.vertices[w[2]] - a).squaredNorm() == 0.0)
      continue;
    order.push_back(i);
  }
  std::vector<bool> odd(n);
  for (std::uint32_t i : order) odd[i] = OddWinding(tris[i]);
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    if (keys[x] != keys[y]) return keys[x] < keys[y];
    if (odd[x] != odd[y]) return static_cast<bool>(odd[y]);
    return x < y;
  });
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t t = order[i];
    const std::uint32_t before = i > 0 ? order[i - 1] : t;
    const bool repeat = i > 0 && keys[before] == keys[t] && odd[before] == odd[t];
    live[t] = repeat ? live[before] : t;
  }

  // Edge uses grouped by edge: bucketed by their first vertex (counting sort), then each
  // vertex's few uses sorted by (second vertex, triangle).
  std::vector<std::size_t> bucket(mesh.vertices.size() + 1, 0);
  for (std::uint32_t i = 0; i < n; ++i)
    if (live[i] == i)
      for (int e = 0; e < 3; ++e) ++bucket[std::min(tris[i][e], tris[i][(e + 1) % 3]) + 1];
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<EdgeUse> uses(bucket.back());
  std::vector<std::size_t> fill(bucket.begin(), bucket.end() - 1);
  std::vector<std::uint32_t> vertex_parent(mesh.vertices.size());
  std::iota(vertex_parent.begin(), vertex_parent.end(), 0u);
  for (std::uint32_t i = 0; i < n; ++i) {
    poll(i);
    if (live[i] != i) continue;
    const Tri& t = tris[i];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t x = t[e], y = t[(e + 1) % 3];
      uses[fill[std::min(x, y)]++] = {std::min(x, y), std::max(x, y), i, t[(e + 2) % 3], x < y};
      Unite(vertex_parent, x, y);
    }
  }
  for (std::size_t v = 0; v + 1 < bucket.size(); ++v)
    std::sort(uses.begin() + static_cast<std::ptrdiff_t>(bucket[v]),
              uses.begin() + static_cast<std::ptrdiff_t>(bucket[v + 1]),
              [](const EdgeUse& x, const EdgeUse& y) { return std::tie(x.b, x.triangle) < std::tie(y.b, y.triangle); });

  stop.ThrowIfStopped();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> unpaired(n, false);  // a triangle with an edge that found no partner
  std::vector<int> partner;
  for (std::size_t i = 0, groups = 0; i < uses.size(); ++groups) {
    poll(groups);
    std::size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    ++out.edges;
    PairUses(uses, i, j, mesh.vertices, keys, partner);
    bool boundary = false;
    for (std::size_t k = 0; k < partner.size(); ++k) {
      const std::uint32_t t = uses[i + k].triangle;
      if (partner[k] < 0) {
        unpaired[t] = true;
        boundary = true;
      } else {
        Unite(parent, t, uses[i + static_cast<std::size_t>(partner[k])].triangle);
      }
    }
    if (boundary) ++out.boundary_edges;
    i = j;
  }

  // Shells numbered in order of their first triangle; a shell of the same triangles as an
  // earlier one is that shell (only shells of equal size are compared).
  std::vector<std::uint32_t> shell_of_root(n, kNoShell);
  std::vector<std::size_t> size;
  std::vector<bool> open;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (live[i] != i) continue;
    std::uint32_t& s = shell_of_root[Find(parent, i)];
    if (s == kNoShell) {
      s = static_cast<std::uint32_t>(size.size());
      size.push_back(0);
      open.push_back(false);
    }
    ++size[s];
    if (unpaired[i]) open[s] = true;
  }
  std::map<std::size_t, int> shells_of_size;
  for (std::size_t k : size) ++shells_of_size[k];
  std::vector<std::vector<Tri>> members(size.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    if (live[i] != i) continue;
    const std::uint32_t s = shell_of_root[Find(parent, i)];
    if (shells_of_size[size[s]] > 1) members[s].push_back(keys[i]);
  }
  std::map<std::vector<Tri>, std::uint32_t> by_members;
  std::vector<std::uint32_t> merged(size.size());
  for (std::size_t s = 0; s < size.size(); ++s) {
    std::uint32_t into = static_cast<std::uint32_t>(out.shell_closed.size());
    if (!members[s].empty()) {
      std::sort(members[s].begin(), members[s].end());
      into = by_members.emplace(std::move(members[s]), into).first->second;
    }
    if (into == out.shell_closed.size()) out.shell_closed.push_back(true);
    merged[s] = into;
    if (open[s]) out.shell_closed[into] = false;
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (live[i] != kNoShell) out.shell_of[i] = merged[shell_of_root[Find(parent, live[i])]];

  out.shells = out.shell_closed.size();
  out.closed_shells = static_cast<std::size_t>(std::count(out.shell_closed.begin(), out.shell_closed.end(), true));
  out.closed = out.shells > 0 && out.closed_shells == out.shells;
  std::vector<bool> counted(mesh.vertices.size(), false);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (live[i] != i) continue;
    const std::uint32_t root = Find(vertex_parent, tris[i][0]);
    if (!counted[root]) {
      counted[root] = true;
      ++out.components;
    }
  }
  return out;
}

}  // namespace nudge

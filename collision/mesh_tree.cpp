#include "collision/mesh_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <numeric>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/geometry/vertex_weld.h"

namespace nudge::collision {
namespace {

std::uint32_t Find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Fixed ray directions for the parity test, none parallel to a coordinate plane.
const std::array<Eigen::Vector3d, 8>& RayDirections() {
  static const std::array<Eigen::Vector3d, 8> dirs = [] {
    std::array<Eigen::Vector3d, 8> d{
        Eigen::Vector3d(0.5773502691896258, 0.5773502691896258, 0.5773502691896258),
        Eigen::Vector3d(0.8017837257372732, -0.2672612419124244, 0.5345224838248488),
        Eigen::Vector3d(-0.3713906763541037, 0.5570860145311556, 0.7427813527082074),
        Eigen::Vector3d(0.2182178902359924, 0.8728715609439696, -0.4364357804719848),
        Eigen::Vector3d(-0.6246950475544243, -0.3123475237772121, 0.7158590492463195),
        Eigen::Vector3d(0.1301889109, -0.9113223763, -0.3905667327),
        Eigen::Vector3d(-0.7071067812, 0.1414213562, -0.6928203230),
        Eigen::Vector3d(0.3015113446, 0.3015113446, -0.9045340337)};
    for (auto& v : d) v.normalize();
    return d;
  }();
  return dirs;
}

/// Whether the ray p + s d, s >= 0, meets the node's box grown by `slack` (slabs in the
/// box's frame; a direction parallel to a slab meets it only from inside).
bool RayMeetsBox(const TreeNode& box, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double slack) {
  const Eigen::Vector3d q = box.aligned ? Eigen::Vector3d(p - box.box_centre) : Eigen::Vector3d(box.axes.transpose() * (p - box.box_centre));
  const Eigen::Vector3d e = box.aligned ? d : Eigen::Vector3d(box.axes.transpose() * d);
  double t_near = 0.0, t_far = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double h = box.box_half[k] + slack;
    if (e[k] == 0.0) {
      if (std::abs(q[k]) > h) return false;
      continue;
    }
    const double t1 = (-h - q[k]) / e[k], t2 = (h - q[k]) / e[k];
    t_near = std::max(t_near, std::min(t1, t2));
    t_far = std::min(t_far, std::max(t1, t2));
    if (t_far < t_near) return false;
  }
  return true;
}

}  // namespace

MeshTree::MeshTree(const TriangleMesh& mesh, bool oriented_boxes, const StopSignal& stop) {
  // Weld vertices by exact position (a hash: core/geometry/vertex_weld.h).
  stop.ThrowIfStopped();
  std::vector<std::uint32_t> weld;
  WeldByPosition(mesh.vertices, weld, &vertices_);
  stop.ThrowIfStopped();
  // Shells over every copy (the reversed copies too), on the welded vertices.
  TriangleMesh soup;
  soup.vertices = vertices_;
  for (const auto* list : {&mesh.triangles, &mesh.reversed_copies})
    for (const auto& t : *list) soup.triangles.push_back({weld[t[0]], weld[t[1]], weld[t[2]]});
  closure_ = AnalyseClosure(soup, stop);
  // Drop zero-area triangles and repeats (either winding); the kept one collects the
  // closed shells of all its copies.
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const {
      std::uint64_t h = (static_cast<std::uint64_t>(k[0]) << 32 | k[1]) * 0x9E3779B97F4A7C15ULL;
      h ^= (h >> 29) ^ (static_cast<std::uint64_t>(k[2]) * 0xBF58476D1CE4E5B9ULL);
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, KeyHash> kept;
  kept.reserve(soup.triangles.size());
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
    if ((i & 0xffff) == 0) stop.ThrowIfStopped();
    const std::array<std::uint32_t, 3>& w = soup.triangles[i];
    const Eigen::Vector3d n =
        (vertices_[w[1]] - vertices_[w[0]]).cross(vertices_[w[2]] - vertices_[w[0]]);
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || n.squaredNorm() == 0.0) {
      ++degenerates_removed_;
      continue;
    }
    std::array<std::uint32_t, 3> key = w;
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = kept.emplace(key, static_cast<std::uint32_t>(triangles_.size()));
    if (inserted) {
      triangles_.push_back(w);
      solid_shells_.push_back({kNoShell, kNoShell});
    } else {
      ++duplicates_removed_;
    }
    const std::uint32_t shell = closure_.shell_of[i];
    if (shell == kNoShell || !closure_.shell_closed[shell]) continue;
    auto& slots = solid_shells_[it->second];
    // One copy per winding, so at most two distinct shells.
    if (slots[0] == kNoShell) slots[0] = shell;
    else if (slots[0] != shell) slots[1] = shell;
  }
  closure_.shell_of.clear();
  closure_.shell_of.shrink_to_fit();

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(vertices_[t[k]]);
      hi = hi.cwiseMax(vertices_[t[k]]);
    }
  if (triangles_.empty()) return;
  scale_ = std::max((hi - lo).norm(), 1e-300);

  // Components, one representative vertex each.
  std::vector<std::uint32_t> parent(vertices_.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& t : triangles_) {
    const std::uint32_t a = Find(parent, t[0]), b = Find(parent, t[1]), c = Find(parent, t[2]);
    parent[a] = c;
    parent[b] = c;
  }
  std::vector<bool> root_seen(vertices_.size(), false);
  for (const auto& t : triangles_) {
    const std::uint32_t root = Find(parent, t[0]);
    if (!root_seen[root]) {
      root_seen[root] = true;
      representatives_.push_back(t[0]);
    }
  }

  stop.ThrowIfStopped();
  BuildTree(stop);
  if (oriented_boxes) FitOrientedBoxes(stop);
}

namespace {

/// A node of the tree while it is built (children by index; leaves are triangles 0..n-1).
struct BuildNode {
  Eigen::Vector3d lo, hi;
  std::array<std::int32_t, 2> child{-1, -1};
  std::int32_t triangle = -1;
  std::int32_t count = 1;  ///< triangles in the subtree
};

/// Bullet's btDbvt measure of a box for bottom-up merging: volume plus the sum of edges.
double BoxSize(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d e = hi - lo;
  return e.prod() + e.sum();
}

// Ranges of at most this many triangles are merged bottom up, as in btDbvt.
constexpr std::size_t kBottomUpBelow = 128;

}  // namespace

void MeshTree::BuildTree(const StopSignal& stop) {
  const std::size_t n = triangles_.size();
  std::vector<BuildNode> build(n);
  std::vector<Eigen::Vector3d> mid(n);
  for (std::size_t t = 0; t < n; ++t) {
    build[t].lo = Corner(t, 0).cwiseMin(Corner(t, 1)).cwiseMin(Corner(t, 2));
    build[t].hi = Corner(t, 0).cwiseMax(Corner(t, 1)).cwiseMax(Corner(t, 2));
    build[t].triangle = static_cast<std::int32_t>(t);
    mid[t] = 0.5 * (build[t].lo + build[t].hi);
  }
  build.reserve(2 * n);
  const auto merge = [&build](std::int32_t a, std::int32_t b) {
    BuildNode node;
    node.lo = build[static_cast<std::size_t>(a)].lo.cwiseMin(build[static_cast<std::size_t>(b)].lo);
    node.hi = build[static_cast<std::size_t>(a)].hi.cwiseMax(build[static_cast<std::size_t>(b)].hi);
    node.child = {a, b};
    node.count = build[static_cast<std::size_t>(a)].count + build[static_cast<std::size_t>(b)].count;
    build.push_back(node);
    return static_cast<std::int32_t>(build.size() - 1);
  };
  // Greedy bottom-up: merge the pair whose union is smallest until one node is left (what
  // btDbvt does, there in k^3); each node keeps its best partner, so it takes k^2 here.
  const auto bottom_up = [&](std::vector<std::int32_t> ids) {
    const auto cost = [&build](std::int32_t x, std::int32_t y) {
      const BuildNode& a = build[static_cast<std::size_t>(x)];
      const BuildNode& b = build[static_cast<std::size_t>(y)];
      return BoxSize(a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi));
    };
    std::vector<std::size_t> partner(ids.size());
    std::vector<double> best(ids.size(), INFINITY);
    const auto refresh = [&](std::size_t i) {
      best[i] = INFINITY;
      for (std::size_t j = 0; j < ids.size(); ++j) {
        if (j == i) continue;
        const double c = cost(ids[i], ids[j]);
        if (c < best[i]) {
          best[i] = c;
          partner[i] = j;
        }
      }
    };
    for (std::size_t i = 0; i < ids.size(); ++i) refresh(i);
    while (ids.size() > 1) {
      const std::size_t i = static_cast<std::size_t>(std::min_element(best.begin(), best.end()) - best.begin());
      const std::size_t j = partner[i];
      const std::size_t lo = std::min(i, j), hi = std::max(i, j);
      ids[lo] = merge(ids[i], ids[j]);
      ids.erase(ids.begin() + static_cast<std::ptrdiff_t>(hi));
      best.erase(best.begin() + static_cast<std::ptrdiff_t>(hi));
      partner.erase(partner.begin() + static_cast<std::ptrdiff_t>(hi));
      for (std::size_t k = 0; k < ids.size(); ++k) {
        if (k == lo) continue;
        if (partner[k] == lo || partner[k] == hi) {
          refresh(k);  // its partner was merged away
          continue;
        }
        if (partner[k] > hi) --partner[k];
        const double c = cost(ids[k], ids[lo]);
        if (c < best[k]) {
          best[k] = c;
          partner[k] = lo;
        }
      }
      if (ids.size() > 1) refresh(lo);
    }
    return ids.front();
  };
  std::vector<std::int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Top down: split a range at the centre of its box along the axis that divides the
  // triangles' centres most evenly (btDbvt's top-down rule); stable_partition keeps the
  // tree independent of the standard library. When no axis leaves 1/256 of the triangles
  // on each side (btDbvt takes any split; this bounds the depth), the median along the
  // longest side of the centres instead.
  const auto top_down = [&](auto&& self, std::size_t begin, std::size_t end) -> std::int32_t {
    const std::size_t count = end - begin;
    if (count >= 4096) stop.ThrowIfStopped();  // each such node scans its triangles
    if (count <= kBottomUpBelow)
      return bottom_up(std::vector<std::int32_t>(order.begin() + static_cast<std::ptrdiff_t>(begin),
                                                 order.begin() + static_cast<std::ptrdiff_t>(end)));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    Eigen::Vector3d mid_lo = lo, mid_hi = hi;
    for (std::size_t k = begin; k < end; ++k) {
      const auto t = static_cast<std::size_t>(order[k]);
      lo = lo.cwiseMin(build[t].lo);
      hi = hi.cwiseMax(build[t].hi);
      mid_lo = mid_lo.cwiseMin(mid[t]);
      mid_hi = mid_hi.cwiseMax(mid[t]);
    }
    const Eigen::Vector3d org = 0.5 * (lo + hi);
    std::array<std::size_t, 3> above{0, 0, 0};
    for (std::size_t k = begin; k < end; ++k)
      for (int a = 0; a < 3; ++a) above[a] += mid[static_cast<std::size_t>(order[k])][a] > org[a] ? 1 : 0;
    int axis = -1;
    std::size_t best_smaller = 0;
    for (int a = 0; a < 3; ++a) {
      const std::size_t smaller = std::min(above[a], count - above[a]);
      if (smaller > best_smaller) {
        best_smaller = smaller;
        axis = a;
      }
    }
    const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
    const auto last = order.begin() + static_cast<std::ptrdiff_t>(end);
    std::size_t half = 0;
    if (axis >= 0 && best_smaller >= std::max<std::size_t>(1, count / 256)) {
      const auto split = std::stable_partition(
          first, last, [&](std::int32_t t) { return !(mid[static_cast<std::size_t>(t)][axis] > org[axis]); });
      half = begin + static_cast<std::size_t>(split - first);
    } else {
      (mid_hi - mid_lo).maxCoeff(&axis);
      half = begin + count / 2;
      std::nth_element(first, order.begin() + static_cast<std::ptrdiff_t>(half), last,
                       [&](std::int32_t a, std::int32_t b) {
                         const double ma = mid[static_cast<std::size_t>(a)][axis];
                         const double mb = mid[static_cast<std::size_t>(b)][axis];
                         return ma < mb || (ma == mb && a < b);
                       });
    }
    const std::int32_t a = self(self, begin, half);
    const std::int32_t b = self(self, half, end);
    return merge(a, b);
  };
  const std::int32_t root = top_down(top_down, 0, n);

  // Flatten depth first: (build node, index of the node whose second child it is, or -1);
  // a subtree of at most kLeafTriangles triangles becomes one leaf, its triangles next in
  // `leaf_order`.
  std::vector<std::uint32_t> leaf_order;
  leaf_order.reserve(n);
  std::vector<std::int32_t> below;
  std::vector<std::pair<std::int32_t, std::int32_t>> stack{{root, -1}};
  while (!stack.empty()) {
    const auto [b, parent] = stack.back();
    stack.pop_back();
    const BuildNode& from = build[static_cast<std::size_t>(b)];
    const auto index = static_cast<std::int32_t>(nodes_.size());
    if (parent >= 0) nodes_[static_cast<std::size_t>(parent)].second_child = index;
    TreeNode node;
    node.box_centre = 0.5 * (from.lo + from.hi);
    node.box_half = (0.5 * (from.hi - from.lo)).cwiseMax(0.0);
    // The half extents are rounded up so that the box still holds its corners exactly.
    node.box_half += node.box_half.cwiseAbs() * 1e-15 + node.box_centre.cwiseAbs() * 1e-15;
    if (index == 0) {
      root_centre_ = node.box_centre;
      root_half_ = node.box_half;
    }
    const bool leaf = from.count <= kLeafTriangles;
    if (leaf) {
      node.triangle = static_cast<std::int32_t>(leaf_order.size());
      node.count = from.count;
      below.assign(1, b);
      while (!below.empty()) {  // the subtree's triangles, first child first
        const BuildNode& x = build[static_cast<std::size_t>(below.back())];
        below.pop_back();
        if (x.triangle >= 0) {
          leaf_order.push_back(static_cast<std::uint32_t>(x.triangle));
        } else {
          below.push_back(x.child[1]);
          below.push_back(x.child[0]);
        }
      }
    }
    nodes_.push_back(node);
    if (!leaf) {
      stack.push_back({from.child[1], index});  // popped after the first child's subtree
      stack.push_back({from.child[0], -1});
    }
  }
  nodes_.shrink_to_fit();
  std::vector<std::array<std::uint32_t, 3>> triangles(n);
  std::vector<std::array<std::uint32_t, 2>> shells(n);
  for (std::size_t k = 0; k < n; ++k) {
    triangles[k] = triangles_[leaf_order[k]];
    shells[k] = solid_shells_[leaf_order[k]];
  }
  triangles_ = std::move(triangles);
  solid_shells_ = std::move(shells);
}

namespace {

/// The count, mean and scatter matrix (sum of (p - mean)(p - mean)^T) of a set of points:
/// a node's from its children's in O(1) (Chan, Golub and LeVeque's pairwise update, stable
/// where the points lie far from the origin), instead of from every corner of its subtree.
struct Moments {
  double count = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
};

Moments Merged(const Moments& a, const Moments& b) {
  Moments m;
  m.count = a.count + b.count;
  const Eigen::Vector3d d = b.mean - a.mean;
  m.mean = a.mean + d * (b.count / m.count);
  m.scatter = a.scatter + b.scatter + d * d.transpose() * (a.count * b.count / m.count);
  return m;
}

}  // namespace

void MeshTree::FitOrientedBoxes(const StopSignal& stop) {
  // Subtree of node i: nodes [i, end[i]) in depth-first order; children follow their node,
  // so a pass from the last node up meets both children before their parent.
  const std::size_t n = nodes_.size();
  std::vector<std::size_t> end(n);
  std::vector<Moments> moments(n);
  for (std::size_t i = n; i-- > 0;) {
    if ((i & 1023) == 0) stop.ThrowIfStopped();
    const TreeNode& node = nodes_[i];
    if (node.Leaf()) {
      end[i] = i + 1;
      Moments& m = moments[i];
      for (std::int32_t t = node.triangle; t < node.triangle + node.count; ++t)
        for (int k = 0; k < 3; ++k) m.mean += Corner(static_cast<std::size_t>(t), k);
      m.count = 3.0 * node.count;
      m.mean /= m.count;
      for (std::int32_t t = node.triangle; t < node.triangle + node.count; ++t)
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d d = Corner(static_cast<std::size_t>(t), k) - m.mean;
          m.scatter += d * d.transpose();
        }
    } else {
      const auto second = static_cast<std::size_t>(node.second_child);
      end[i] = end[second];
      moments[i] = Merged(moments[i + 1], moments[second]);
    }
  }
  const double pad = 1e-13 * scale_;
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 1023) == 0) stop.ThrowIfStopped();  // a node costs its subtree's corners
    TreeNode& node = nodes_[i];
    Eigen::Matrix3d axes;
    if (node.Leaf() && node.count == 1) {
      // The triangle's own frame: longest edge, in-plane normal to it, triangle normal.
      const auto t = static_cast<std::size_t>(node.triangle);
      const Eigen::Vector3d e[3] = {Corner(t, 1) - Corner(t, 0), Corner(t, 2) - Corner(t, 1), Corner(t, 0) - Corner(t, 2)};
      int longest = 0;
      for (int k = 1; k < 3; ++k)
        if (e[k].squaredNorm() > e[longest].squaredNorm()) longest = k;
      const Eigen::Vector3d x = e[longest].normalized();
      const Eigen::Vector3d z = e[0].cross(e[1]).normalized();
      axes.col(0) = x;
      axes.col(1) = z.cross(x).normalized();
      axes.col(2) = z;
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moments[i].scatter);
      axes = solver.eigenvectors();
      if (!axes.allFinite()) continue;
      axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();  // right-handed, orthonormal
      axes.col(1) = axes.col(2).cross(axes.col(0)).normalized();
      axes.col(0).normalize();
    }
    // The box holds every corner of the subtree exactly: each is projected.
    const Eigen::Matrix3d to_box = axes.transpose();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (std::size_t j = i; j < end[i]; ++j) {
      const TreeNode& leaf = nodes_[j];
      if (!leaf.Leaf()) continue;
      for (std::int32_t t = leaf.triangle; t < leaf.triangle + leaf.count; ++t)
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d q = to_box * Corner(static_cast<std::size_t>(t), k);
          lo = lo.cwiseMin(q);
          hi = hi.cwiseMax(q);
        }
    }
    const Eigen::Vector3d half = (0.5 * (hi - lo)).array() + pad;
    const Eigen::Vector3d aligned_half = node.box_half.array() + pad;  // still the aligned box
    if (half.prod() < aligned_half.prod() * 0.98) {
      node.axes = axes;
      node.box_centre = axes * (0.5 * (lo + hi));
      node.box_half = half;
      node.aligned = false;
    }
  }
}

int MeshTree::CrossShells(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                          std::vector<std::uint32_t>& crossed) const {
  const double slack = 1e-12 * scale_;
  const double bary_eps = 1e-9;
  crossed.clear();
  // Scratch kept per thread (clones share one const tree): no allocation per query.
  thread_local std::vector<std::int32_t> stack;
  stack.assign(1, 0);
  while (!stack.empty()) {
    const TreeNode& node = nodes_[static_cast<std::size_t>(stack.back())];
    const std::int32_t index = stack.back();
    stack.pop_back();
    if (!RayMeetsBox(node, p, d, slack)) continue;
    if (!node.Leaf()) {
      stack.push_back(node.second_child);
      stack.push_back(index + 1);
      continue;
    }
    for (std::int32_t leaf_t = node.triangle; leaf_t < node.triangle + node.count; ++leaf_t) {
      const auto t = static_cast<std::size_t>(leaf_t);
      const std::array<std::uint32_t, 2>& shells = solid_shells_[t];
      if (shells[0] == kNoShell) continue;  // only open shells hold it: no volume to count
      const Eigen::Vector3d& a = Corner(t, 0);
      const Eigen::Vector3d e1 = Corner(t, 1) - a, e2 = Corner(t, 2) - a;
      const Eigen::Vector3d pvec = d.cross(e2);
      const double det = e1.dot(pvec);
      const Eigen::Vector3d tvec = p - a;
      const Eigen::Vector3d normal = e1.cross(e2);
      const double plane_distance = normal.dot(tvec) / normal.norm();
      if (std::abs(det) <= 1e-12 * e1.norm() * e2.norm()) {
        // Ray parallel to the triangle's plane: it can only graze it.
        if (std::abs(plane_distance) <= slack) return -1;
        continue;
      }
      const double inv_det = 1.0 / det;
      const double u = tvec.dot(pvec) * inv_det;
      const Eigen::Vector3d qvec = tvec.cross(e1);
      const double v = d.dot(qvec) * inv_det;
      if (u < -bary_eps || v < -bary_eps || u + v > 1.0 + bary_eps) continue;
      if (std::abs(plane_distance) <= slack) return -2;  // p on the triangle
      const double s = e2.dot(qvec) * inv_det;
      if (s <= 0.0) continue;
      if (u < bary_eps || v < bary_eps || u + v > 1.0 - bary_eps) return -1;  // edge or vertex
      for (std::uint32_t shell : shells)
        if (shell != kNoShell) crossed.push_back(shell);
    }
  }
  return 0;
}

bool MeshTree::ContainsPoint(const Eigen::Vector3d& p) const {
  if (nodes_.empty() || !Solid()) return false;
  thread_local std::vector<std::uint32_t> crossed;
  for (const auto& d : RayDirections()) {
    const int status = CrossShells(p, d, crossed);
    if (status == -2) return true;
    if (status < 0) continue;
    // Inside a shell: crossed it an odd number of times. With one closed shell every
    // crossing is of that shell (a triangle holds two entries only for two shells).
    if (closure_.closed_shells == 1) return crossed.size() % 2 == 1;
    std::sort(crossed.begin(), crossed.end());
    for (std::size_t i = 0; i < crossed.size();) {
      std::size_t j = i;
      while (j < crossed.size() && crossed[j] == crossed[i]) ++j;
      if ((j - i) % 2 == 1) return true;
      i = j;
    }
    return false;
  }
  // Every direction grazed something: p is, to rounding, on an edge of the surface.
  return true;
}

}  // namespace nudge::collision

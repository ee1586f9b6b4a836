#include "collision/mesh_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <utility>

#include <Eigen/Eigenvalues>

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

namespace nudge::collision {
namespace {

std::uint32_t Find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

btVector3 Bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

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

}  // namespace

MeshTree::MeshTree(const TriangleMesh& mesh, bool oriented_boxes) {
  // Weld vertices by exact position.
  std::map<std::array<double, 3>, std::uint32_t> index_of;
  std::vector<std::uint32_t> weld(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const auto [it, inserted] = index_of.emplace(std::array<double, 3>{v.x(), v.y(), v.z()},
                                                 static_cast<std::uint32_t>(vertices_.size()));
    if (inserted) vertices_.push_back(v);
    weld[i] = it->second;
  }
  // Drop zero-area triangles and repeats (either winding).
  std::set<std::array<std::uint32_t, 3>> seen;
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> w{weld[t[0]], weld[t[1]], weld[t[2]]};
    const Eigen::Vector3d n =
        (vertices_[w[1]] - vertices_[w[0]]).cross(vertices_[w[2]] - vertices_[w[0]]);
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || n.squaredNorm() == 0.0) {
      ++degenerates_removed_;
      continue;
    }
    std::array<std::uint32_t, 3> key = w;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) {
      ++duplicates_removed_;
      continue;
    }
    triangles_.push_back(w);
  }
  // Keep only vertices that triangles use, so representatives are real surface points.
  TriangleMesh cleaned;
  cleaned.vertices = vertices_;
  cleaned.triangles = triangles_;
  closure_ = AnalyseClosure(cleaned);

  corners_.reserve(3 * triangles_.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      corners_.push_back(vertices_[t[k]]);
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
  std::set<std::uint32_t> roots;
  for (const auto& t : triangles_)
    if (roots.insert(Find(parent, t[0])).second) representatives_.push_back(t[0]);

  // Bullet builds the tree; it is then flattened.
  btDbvt dbvt;
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const Eigen::Vector3d a = Corner(i, 0), b = Corner(i, 1), c = Corner(i, 2);
    const btDbvtVolume box =
        btDbvtVolume::FromMM(Bt(a.cwiseMin(b).cwiseMin(c)), Bt(a.cwiseMax(b).cwiseMax(c)));
    dbvt.insert(box, reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
  }
  dbvt.optimizeTopDown();
  nodes_.reserve(2 * triangles_.size());
  // Depth first: (bullet node, index of the parent whose second_child is this node or -1).
  std::vector<std::pair<const btDbvtNode*, std::int32_t>> stack{{dbvt.m_root, -1}};
  while (!stack.empty()) {
    const auto [n, parent_index] = stack.back();
    stack.pop_back();
    const auto index = static_cast<std::int32_t>(nodes_.size());
    if (parent_index >= 0) nodes_[static_cast<std::size_t>(parent_index)].second_child = index;
    TreeNode node;
    const btVector3 mi = n->volume.Mins(), mx = n->volume.Maxs();
    const Eigen::Vector3d lo_n(mi.x(), mi.y(), mi.z()), hi_n(mx.x(), mx.y(), mx.z());
    node.centre = 0.5 * (lo_n + hi_n);
    node.half = (0.5 * (hi_n - lo_n)).cwiseMax(0.0);
    // The half extents are rounded up so that the box still holds its corners exactly.
    node.half += node.half.cwiseAbs() * 1e-15 + node.centre.cwiseAbs() * 1e-15;
    node.box_centre = node.centre;
    node.box_half = node.half;
    if (n->isleaf()) {
      node.triangle = static_cast<std::int32_t>(reinterpret_cast<std::intptr_t>(n->data));
      nodes_.push_back(node);
    } else {
      nodes_.push_back(node);
      stack.push_back({n->childs[1], index});  // popped after the first child's subtree
      stack.push_back({n->childs[0], -1});
    }
  }
  if (oriented_boxes) FitOrientedBoxes();
}

void MeshTree::FitOrientedBoxes() {
  // Subtree of node i: nodes [i, end[i]) in depth-first order.
  const std::size_t n = nodes_.size();
  std::vector<std::size_t> end(n);
  for (std::size_t i = n; i-- > 0;)
    end[i] = nodes_[i].Leaf() ? i + 1 : end[static_cast<std::size_t>(nodes_[i].second_child)];
  const double pad = 1e-13 * scale_;
  std::vector<const Eigen::Vector3d*> points;
  for (std::size_t i = 0; i < n; ++i) {
    TreeNode& node = nodes_[i];
    points.clear();
    for (std::size_t j = i; j < end[i]; ++j)
      if (nodes_[j].Leaf())
        for (int k = 0; k < 3; ++k) points.push_back(&Corner(static_cast<std::size_t>(nodes_[j].triangle), k));
    Eigen::Matrix3d axes;
    if (node.Leaf()) {
      // The triangle's own frame: longest edge, in-plane normal to it, triangle normal.
      const Eigen::Vector3d e[3] = {*points[1] - *points[0], *points[2] - *points[1], *points[0] - *points[2]};
      int longest = 0;
      for (int k = 1; k < 3; ++k)
        if (e[k].squaredNorm() > e[longest].squaredNorm()) longest = k;
      const Eigen::Vector3d x = e[longest].normalized();
      const Eigen::Vector3d z = e[0].cross(e[1]).normalized();
      axes.col(0) = x;
      axes.col(1) = z.cross(x).normalized();
      axes.col(2) = z;
    } else {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto* p : points) mean += *p;
      mean /= static_cast<double>(points.size());
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const auto* p : points) cov += (*p - mean) * (*p - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
      axes = solver.eigenvectors();
      if (!axes.allFinite()) continue;
      axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();  // right-handed, orthonormal
      axes.col(1) = axes.col(2).cross(axes.col(0)).normalized();
      axes.col(0).normalize();
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const auto* p : points) {
      const Eigen::Vector3d q = axes.transpose() * *p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const Eigen::Vector3d half = (0.5 * (hi - lo)).array() + pad;
    const Eigen::Vector3d aligned_half = node.half.array() + pad;
    if (half.prod() < aligned_half.prod() * 0.98) {
      node.axes = axes;
      node.box_centre = axes * (0.5 * (lo + hi));
      node.box_half = half;
      node.aligned = false;
    }
  }
}

int MeshTree::CountCrossings(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const {
  const Eigen::Vector3d inv = d.cwiseInverse();
  const double slack = 1e-12 * scale_;
  const double bary_eps = 1e-9;
  int crossings = 0;
  std::vector<std::int32_t> stack{0};
  while (!stack.empty()) {
    const TreeNode& node = nodes_[static_cast<std::size_t>(stack.back())];
    const std::int32_t index = stack.back();
    stack.pop_back();
    const Eigen::Vector3d t1 = (node.centre - node.half.array().matrix() - Eigen::Vector3d::Constant(slack) - p).cwiseProduct(inv);
    const Eigen::Vector3d t2 = (node.centre + node.half + Eigen::Vector3d::Constant(slack) - p).cwiseProduct(inv);
    const double t_near = t1.cwiseMin(t2).maxCoeff();
    const double t_far = t1.cwiseMax(t2).minCoeff();
    if (t_far < std::max(t_near, 0.0)) continue;
    if (!node.Leaf()) {
      stack.push_back(node.second_child);
      stack.push_back(index + 1);
      continue;
    }
    const auto t = static_cast<std::size_t>(node.triangle);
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
    ++crossings;
  }
  return crossings;
}

bool MeshTree::ContainsPoint(const Eigen::Vector3d& p) const {
  if (nodes_.empty()) return false;
  for (const auto& d : RayDirections()) {
    const int crossings = CountCrossings(p, d);
    if (crossings == -2) return true;
    if (crossings >= 0) return crossings % 2 == 1;
  }
  // Every direction grazed something: p is, to rounding, on an edge of the surface.
  return true;
}

}  // namespace nudge::collision

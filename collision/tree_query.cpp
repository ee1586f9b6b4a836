#include "collision/tree_query.h"

#include <algorithm>
#include <cmath>

#include "collision/triangle_separation.h"

namespace nudge::collision {
namespace {

double Size(const TreeNode& n) { return n.box_half.x() + n.box_half.y() + n.box_half.z(); }

}  // namespace

TreeQuery::TreeQuery(const MeshTree& robot)
    : robot_(&robot),
      transformed_(robot.Vertices().size()),
      stamp_(robot.Vertices().size(), 0) {
  placed_.resize(robot.Nodes().size());
  placed_stamp_.assign(robot.Nodes().size(), 0);
  stack_.reserve(256);
}

void TreeQuery::NextGeneration() {
  if (++generation_ == 0) {  // wrapped: invalidate every cached entry
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    std::fill(placed_stamp_.begin(), placed_stamp_.end(), 0u);
    generation_ = 1;
  }
}

const PlacedBox& TreeQuery::Placed(std::int32_t node, const RelativePose& X_PR) {
  const auto n = static_cast<std::size_t>(node);
  if (placed_stamp_[n] != generation_) {
    placed_stamp_[n] = generation_;
    placed_[n] = Place(robot_->Nodes()[n], X_PR);
  }
  return placed_[n];
}

bool TreeQuery::Separated(std::int32_t robot_node, const TreeNode& part_node,
                          const RelativePose& X_PR, double tolerance) {
  ++node_tests;
  const PlacedBox& placed = Placed(robot_node, X_PR);
  if (HullsSeparated(placed, part_node, tolerance)) return true;
  Eigen::Matrix3d R;
  Eigen::Vector3d T;
  InPartBox(placed, part_node, R, T);
  return BoxesSeparated(R, T, part_node.box_half,
                        robot_->Nodes()[static_cast<std::size_t>(robot_node)].box_half, tolerance);
}


void TreeQuery::RobotCorners(std::size_t t, const RelativePose& X_PR, Eigen::Vector3d* out) {
  const auto& tri = robot_->Triangles()[t];
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = tri[k];
    if (stamp_[v] != generation_) {
      stamp_[v] = generation_;
      transformed_[v] = X_PR.Apply(robot_->Vertices()[v]);
    }
    out[k] = transformed_[v];
  }
}

bool TreeQuery::HintTouches(const MeshTree& part, const RelativePose& X_PR, double tolerance,
                            const ContactHint& hint) {
  if (hint.robot_triangle < 0 || hint.part_triangle < 0) return false;
  Eigen::Vector3d r[3];
  RobotCorners(static_cast<std::size_t>(hint.robot_triangle), X_PR, r);
  const Eigen::Vector3d p[3] = {part.Corner(static_cast<std::size_t>(hint.part_triangle), 0),
                                part.Corner(static_cast<std::size_t>(hint.part_triangle), 1),
                                part.Corner(static_cast<std::size_t>(hint.part_triangle), 2)};
  ++triangle_tests;
  return !TrianglesSeparated(r, p, tolerance);
}

template <typename LeafPair, typename PruneTolerance>
bool TreeQuery::Descend(const MeshTree& part, const RelativePose& X_PR, LeafPair&& touches,
                        PruneTolerance&& prune_tolerance) {
  const auto& rn = robot_->Nodes();
  const auto& pn = part.Nodes();
  stack_.clear();
  stack_.emplace_back(0, 0);
  Eigen::Vector3d r[3];
  while (!stack_.empty()) {
    const auto [ri, pi] = stack_.back();
    stack_.pop_back();
    const TreeNode& a = rn[static_cast<std::size_t>(ri)];
    const TreeNode& b = pn[static_cast<std::size_t>(pi)];
    if (a.Leaf() && b.Leaf()) {  // every triangle pair of the two leaves
      for (std::int32_t rt = a.triangle; rt < a.triangle + a.count; ++rt) {
        RobotCorners(static_cast<std::size_t>(rt), X_PR, r);
        for (std::int32_t ptri = b.triangle; ptri < b.triangle + b.count; ++ptri) {
          const auto pt = static_cast<std::size_t>(ptri);
          const Eigen::Vector3d p[3] = {part.Corner(pt, 0), part.Corner(pt, 1), part.Corner(pt, 2)};
          ++triangle_tests;
          if (touches(r, p)) {
            last_contact_ = ContactHint{rt, ptri};
            return true;
          }
        }
      }
      continue;
    }
    const bool split_robot = b.Leaf() || (!a.Leaf() && Size(a) > Size(b));
    // Children are tested before being pushed, which keeps the stack short.
    std::pair<std::int32_t, std::int32_t> c0, c1;
    if (split_robot) {
      c0 = {ri + 1, pi};
      c1 = {a.second_child, pi};
    } else {
      c0 = {ri, pi + 1};
      c1 = {ri, b.second_child};
    }
    for (const auto& c : {c1, c0})
      if (!Separated(c.first, pn[static_cast<std::size_t>(c.second)], X_PR, prune_tolerance()))
        stack_.push_back(c);
  }
  return false;
}

TreeQuery::Result TreeQuery::Collide(const MeshTree& part, const RelativePose& X_PR,
                                     double tolerance, ContactHint& hint) {
  Result out;
  const auto& rn = robot_->Nodes();
  const auto& pn = part.Nodes();
  if (rn.empty() || pn.empty()) return out;
  NextGeneration();
  if (Separated(0, pn[0], X_PR, tolerance)) return out;
  out.roots_overlap = true;
  if (HintTouches(part, X_PR, tolerance, hint)) {
    out.contact = true;
    return out;
  }
  const auto touches = [tolerance](const Eigen::Vector3d* r, const Eigen::Vector3d* p) {
    return !TrianglesSeparated(r, p, tolerance);
  };
  if (Descend(part, X_PR, touches, [tolerance] { return tolerance; })) {
    hint = last_contact_;
    out.contact = true;
  }
  return out;
}

TreeQuery::Result TreeQuery::Clearance(const MeshTree& part, const RelativePose& X_PR,
                                       double tolerance, double cap, double useful,
                                       ContactHint& hint) {
  Result out;
  const auto& rn = robot_->Nodes();
  const auto& pn = part.Nodes();
  out.lower_bound = cap;
  if (rn.empty() || pn.empty()) return out;
  NextGeneration();
  if (Separated(0, pn[0], X_PR, cap)) return out;
  out.roots_overlap = !Separated(0, pn[0], X_PR, tolerance);
  if (out.roots_overlap && HintTouches(part, X_PR, tolerance, hint)) {
    out.contact = true;
    return out;
  }
  double bound = cap;
  bool lost = false;  // bound abandoned: plain collision test from here on
  const auto touches = [&](const Eigen::Vector3d* r, const Eigen::Vector3d* p) {
    if (lost) return !TrianglesSeparated(r, p, tolerance);
    if (TrianglesSeparated(r, p, bound)) return false;
    // Within the bound: how far apart exactly (a lower bound), or touching.
    const double gap = TriangleGapLowerBound(r, p, bound);
    if (gap <= tolerance) return true;
    if (gap < bound) {
      bound = gap;
      if (bound < useful) lost = true;
    }
    return false;
  };
  // Pruned pairs are farther apart than the bound (the 15-axis test with the bound as
  // tolerance: edge axes are not unit, which only makes it conservative).
  if (Descend(part, X_PR, touches, [&] { return lost ? tolerance : bound; })) {
    hint = last_contact_;
    out.contact = true;
    out.lower_bound = 0.0;
    return out;
  }
  out.lower_bound = lost ? 0.0 : bound;
  return out;
}

}  // namespace nudge::collision

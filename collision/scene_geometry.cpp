#include "collision/scene_geometry.h"

#include <unordered_map>
#include <utility>

#include "collision/mesh_identity.h"

namespace nudge::collision {
namespace {

bool InBox(const TreeNode& box, const Eigen::Vector3d& p) {
  return ((box.axes.transpose() * (p - box.box_centre)).cwiseAbs().array() <= box.box_half.array()).all();
}

}  // namespace

PartTrees::PartTrees(const std::vector<Part>& parts, const StopSignal& stop) {
  std::unordered_multimap<std::size_t, std::size_t> first_with_hash;  // hash -> part index
  trees_.reserve(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    stop.ThrowIfStopped();
    const TriangleMesh& mesh = parts[i].mesh;
    const std::size_t hash = MeshHash(mesh);
    std::shared_ptr<const MeshTree> tree;
    const auto [begin, end] = first_with_hash.equal_range(hash);
    for (auto it = begin; it != end && !tree; ++it)
      if (SameMesh(parts[it->second].mesh, mesh)) tree = trees_[it->second];
    if (!tree) {
      tree = std::make_shared<const MeshTree>(mesh, true, stop);
      first_with_hash.emplace(hash, i);
      ++distinct_;
    }
    trees_.push_back(std::move(tree));
  }
}

SceneGeometry::SceneGeometry(const Scene& scene, const StopSignal& stop)
    : robot(scene.robot.mesh, true, stop), parts(scene.parts, stop), robot_radius(scene.robot.BoundingRadius()) {
  const auto active = scene.ActivePartIndices();
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& part = scene.parts[i];
    PartPlacement placement;
    placement.R_WP = part.pose.rotation.normalized().toRotationMatrix();
    placement.p_WP = part.pose.position;
    placement.play = part.play;
    for (std::size_t s = 0; s < active.size(); ++s)
      if (active[s] == i) placement.slot = static_cast<int>(s);
    placement.world_box = part.WorldBounds();
    placements.push_back(placement);
  }
}

RelativePose SceneGeometry::RobotInPart(std::size_t i, const Configuration& c) const {
  const PartPlacement& pl = placements[i];
  Eigen::Vector3d p_WP = pl.p_WP;
  if (pl.slot >= 0) p_WP += c.offsets[static_cast<std::size_t>(pl.slot)];
  const Eigen::Matrix3d R_WR = c.robot.rotation.toRotationMatrix();
  return RelativePose(pl.R_WP.transpose() * R_WR, pl.R_WP.transpose() * (c.robot.position - p_WP));
}

Aabb SceneGeometry::PartBox(std::size_t i, const Configuration& c) const {
  const PartPlacement& pl = placements[i];
  Aabb box = pl.world_box;
  if (pl.slot >= 0 && !box.Empty()) {
    box.min += c.offsets[static_cast<std::size_t>(pl.slot)];
    box.max += c.offsets[static_cast<std::size_t>(pl.slot)];
  }
  return box;
}

Aabb SceneGeometry::RobotBox(const Pose& X_WR) const {
  Aabb box;
  if (robot.Nodes().empty()) return box;
  const Eigen::Matrix3d R = X_WR.rotation.toRotationMatrix();
  const Eigen::Vector3d c = R * robot.RootCentre() + X_WR.position;
  const Eigen::Vector3d h = R.cwiseAbs() * robot.RootHalf();
  const Eigen::Vector3d slack = (c.cwiseAbs() + h).array() * 1e-14;
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(robot_radius * (1 + 1e-14));
  box.min = (c - h - slack).cwiseMax(X_WR.position - r);
  box.max = (c + h + slack).cwiseMin(X_WR.position + r);
  return box;
}

bool OneInsideOther(const MeshTree& robot, const MeshTree& part, const RelativePose& X_PR) {
  if (robot.Nodes().empty() || part.Nodes().empty()) return false;
  if (part.Solid())
    for (std::uint32_t v : robot.ComponentRepresentatives()) {
      const Eigen::Vector3d p = X_PR.Apply(robot.Vertices()[v]);
      if (InBox(part.Root(), p) && part.ContainsPoint(p)) return true;
    }
  if (robot.Solid())
    for (std::uint32_t v : part.ComponentRepresentatives()) {
      const Eigen::Vector3d q = X_PR.ApplyInverse(part.Vertices()[v]);
      if (InBox(robot.Root(), q) && robot.ContainsPoint(q)) return true;
    }
  return false;
}

bool BoxesWithin(const Aabb& a, const Aabb& b, double gap) {
  if (a.Empty() || b.Empty()) return false;
  return ((a.min.array() - gap) <= b.max.array()).all() && ((b.min.array() - gap) <= a.max.array()).all();
}

}  // namespace nudge::collision

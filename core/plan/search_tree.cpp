#include "core/plan/search_tree.h"

#include <algorithm>
#include <string>

#include "core/util/demand.h"

namespace nudge {

bool SameRobotPose(const Configuration& a, const Configuration& b) {
  return a.robot.position == b.robot.position &&
         a.robot.rotation.coeffs() == b.robot.rotation.coeffs();
}

bool SameConfiguration(const Configuration& a, const Configuration& b) {
  return SameRobotPose(a, b) && a.offsets == b.offsets;
}

SearchTree::SearchTree(const ConfigSpace& space, TreeDirection direction,
                       const Configuration& root)
    : direction_(direction), nn_(space) {
  nn_.Add(root);
  parents_.push_back(kNoParent);
}

std::size_t SearchTree::Add(const Configuration& q, std::size_t parent) {
  NUDGE_DEMAND(parent < parents_.size(), "SearchTree::Add: parent " + std::to_string(parent) + " of " +
                                             std::to_string(parents_.size()) + " nodes");
  const std::size_t index = nn_.Add(q);
  parents_.push_back(parent);
  return index;
}

std::vector<std::size_t> SearchTree::RootToNode(std::size_t index) const {
  std::vector<std::size_t> out;
  for (std::size_t i = index; i != kNoParent; i = parents_.at(i)) out.push_back(i);
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Configuration> BackwardSegment(const Configuration& child, const Configuration& parent,
                                           ObstacleInterpolation mode) {
  std::vector<Configuration> out;
  if (mode == ObstacleInterpolation::kTeleport && !SameRobotPose(child, parent) &&
      child.offsets != parent.offsets) {
    Configuration via = parent;
    via.offsets = child.offsets;
    out.push_back(std::move(via));
  }
  out.push_back(parent);
  return out;
}

}  // namespace nudge

#pragma once
// One tree of the planner: configurations in insertion order (node 0 is the root), each
// with its parent's index, over an exact nearest-neighbour structure (core/
// nearest_neighbors.h). Nodes live in one std::vector indexed by integers (STYLE.md habit 9).
//
// A tree has a direction, which says how its edges become path segments:
// - kForward (the start tree): the path runs root -> node, so the edge parent -> child is
//   the segment parent -> child (with teleportation the parts take the child's offsets
//   for every t > 0 of it);
// - kBackward (the goal tree of the bidirectional planner): the tree grows from the goal
//   exactly like a start tree (its edge parent -> child sweeps the robot with the child's
//   offsets, as the extend step checked it), but the path runs node -> root. With
//   teleportation the path keeps the child's offsets during the sweep by passing through a
//   via configuration v = (parent's robot pose, child's offsets): child -> v sweeps the
//   same poses as the edge (in reverse order) and v -> parent is the robot standing still
//   while the parts jump back to the parent's offsets. v is left out when it equals child
//   or parent (robot still, or offsets unchanged), and with linear obstacle interpolation,
//   which runs the same poses backwards. BackwardSegment() gives the configurations.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/plan/nearest_neighbors.h"

namespace nudge {

enum class TreeDirection { kForward, kBackward };

/// Whether two configurations are identical, value for value (robot position, quaternion
/// coefficients, every offset). The extend step's "c != node" (Algorithm 1, lines 4, 11).
bool SameConfiguration(const Configuration& a, const Configuration& b);
/// Whether the robot poses are identical, value for value.
bool SameRobotPose(const Configuration& a, const Configuration& b);

class SearchTree {
 public:
  static constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();

  SearchTree(const ConfigSpace& space, TreeDirection direction, const Configuration& root);

  /// Adds `q` as a child of `parent` (an existing node) and returns its index.
  std::size_t Add(const Configuration& q, std::size_t parent);

  std::size_t Size() const { return nn_.Size(); }
  const Configuration& At(std::size_t index) const { return nn_.At(index); }
  /// The parent's index, kNoParent for the root.
  std::size_t Parent(std::size_t index) const { return parents_.at(index); }
  /// Every node's configuration, in insertion order (for the neighbourhood samplers).
  std::span<const Configuration> Configurations() const { return nn_.Configurations(); }
  TreeDirection Direction() const { return direction_; }
  const ConfigSpace& Space() const { return nn_.Space(); }

  /// The node nearest to q under ConfigSpace::Distance (ties: the earliest node).
  Neighbor Nearest(const Configuration& q) const { return nn_.Nearest(q); }

  /// Node indices from the root down to `index` (root first).
  std::vector<std::size_t> RootToNode(std::size_t index) const;

 private:
  TreeDirection direction_;
  NearestNeighbors nn_;
  std::vector<std::size_t> parents_;
};

/// The via configuration of a backward edge (see the header comment): the configurations
/// the path passes through after `child` up to and including `parent`, i.e. {v, parent}
/// or {parent}. `mode` is the space's obstacle interpolation.
std::vector<Configuration> BackwardSegment(const Configuration& child, const Configuration& parent,
                                           ObstacleInterpolation mode);

}  // namespace nudge

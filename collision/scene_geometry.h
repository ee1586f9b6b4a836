#pragma once
// The read-only geometry both backends share between a checker and its clones: a MeshTree
// per body, each part's placement, and the relative poses a query needs.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "collision/box_separation.h"
#include "collision/mesh_tree.h"
#include "core/space/configuration.h"
#include "core/scene/scene.h"
#include "core/space/stop_condition.h"

namespace nudge::collision {

struct PartPlacement {
  Eigen::Matrix3d R_WP;            ///< rotation at the original pose
  Eigen::Vector3d p_WP;            ///< position at the original pose
  int slot = -1;                   ///< index into Configuration::offsets, -1 when passive
  double play = 0.0;
  Aabb world_box;                  ///< exact world box at the original pose
};

/// The parts' trees, index-aligned with Scene::parts. Parts whose meshes are equal (the same
/// vertices, triangles and reversed copies, bit for bit: one file placed many times) share
/// one tree, built once: an assembly of 200 screws costs one screw's tree.
class PartTrees {
 public:
  const MeshTree& operator[](std::size_t i) const { return *trees_[i]; }
  std::size_t size() const { return trees_.size(); }
  bool empty() const { return trees_.empty(); }
  /// How many trees were built (at most size()).
  std::size_t DistinctCount() const { return distinct_; }
  PartTrees() = default;
  /// A tree per part of `parts`: the tree of an earlier part with an equal mesh, else a new
  /// one; `stop` is polled between parts and inside each build.
  PartTrees(const std::vector<Part>& parts, const StopSignal& stop);

 private:
  std::vector<std::shared_ptr<const MeshTree>> trees_;
  std::size_t distinct_ = 0;
};

struct SceneGeometry {
  /// Builds a MeshTree per distinct body mesh (PartTrees); `stop` is polled between bodies
  /// and inside each build (StopRequested: a scene of thousands of parts, or of a mesh of a
  /// million triangles, takes seconds).
  explicit SceneGeometry(const Scene& scene, const StopSignal& stop = {});

  MeshTree robot;
  PartTrees parts;                        ///< index-aligned with Scene::parts
  std::vector<PartPlacement> placements;  ///< index-aligned with Scene::parts
  double robot_radius = 0.0;

  /// X_PR for part i at configuration c (the part displaced by its offset).
  RelativePose RobotInPart(std::size_t i, const Configuration& c) const;
  /// The part's world box at configuration c.
  Aabb PartBox(std::size_t i, const Configuration& c) const;
  /// A world box holding the robot at pose X_WR: the robot tree's root box under the pose,
  /// cut by the ball of the robot's bounding radius.
  Aabb RobotBox(const Pose& X_WR) const;
};

/// Whether a body lies inside a closed shell of the other with no surface between them: a
/// vertex of each connected component of the robot inside a closed shell of the part, or of
/// the part inside one of the robot (MeshTree::ContainsPoint). Call only when the surfaces
/// do not touch.
bool OneInsideOther(const MeshTree& robot, const MeshTree& part, const RelativePose& X_PR);

/// Whether two boxes are within `gap` of each other (touching boxes overlap).
bool BoxesWithin(const Aabb& a, const Aabb& b, double gap);

}  // namespace nudge::collision

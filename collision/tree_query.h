#pragma once
// Robot tree against one part tree under a relative pose: the exact surface query of the
// Bullet backend. Node pairs are culled by the 15-axis box test (box_separation.h), after
// a three-comparison test of axis-aligned hulls in the part frame (HullsSeparated), leaf
// pairs answered by the exact triangle test (triangle_separation.h). Owns the scratch
// memory of one checker (robot vertices transformed into the part frame, the traversal
// stack), so one TreeQuery serves one thread.

#include <cstdint>
#include <utility>
#include <vector>

#include "collision/box_separation.h"
#include "collision/mesh_tree.h"

namespace nudge::collision {

/// The triangle pair (robot triangle, part triangle) of the last contact with one part,
/// tried first by the next query (coherence: consecutive queries are usually close).
struct ContactHint {
  std::int32_t robot_triangle = -1;
  std::int32_t part_triangle = -1;
};

class TreeQuery {
 public:
  explicit TreeQuery(const MeshTree& robot);

  struct Result {
    bool contact = false;
    bool roots_overlap = false;  ///< the root boxes were not separated
    /// Clearance only: no surface pair is closer than this (0 when the bound fell below
    /// `useful` and was abandoned).
    double lower_bound = 0.0;
  };

  /// Whether some robot triangle and part triangle are within `tolerance`.
  Result Collide(const MeshTree& part, const RelativePose& X_PR, double tolerance,
                 ContactHint& hint);
  /// As Collide, and when there is no contact a lower bound on the surface distance,
  /// capped at `cap`; refining stops (bound 0) once it drops below `useful`.
  Result Clearance(const MeshTree& part, const RelativePose& X_PR, double tolerance,
                   double cap, double useful, ContactHint& hint);

  /// Counters since construction, for benchmarks.
  std::uint64_t node_tests = 0;
  std::uint64_t triangle_tests = 0;

 private:
  /// Loads the part-frame corners of robot triangle t into out[0..2].
  void RobotCorners(std::size_t t, const RelativePose& X_PR, Eigen::Vector3d* out);
  bool HintTouches(const MeshTree& part, const RelativePose& X_PR, double tolerance,
                   const ContactHint& hint);

  /// The robot node's box placed in the part frame of the current query (cached).
  const PlacedBox& Placed(std::int32_t node, const RelativePose& X_PR);
  /// Starts a query: invalidates the caches.
  void NextGeneration();
  bool Separated(std::int32_t robot_node, const TreeNode& part_node, const RelativePose& X_PR,
                 double tolerance);
  /// The descent Collide and Clearance share, from the root pair: a leaf pair for which
  /// `touches(robot_corners, part_corners)` holds ends it (true, the pair in last_contact_);
  /// a child pair is kept when its boxes are within `prune_tolerance()`, read at each test.
  template <typename LeafPair, typename PruneTolerance>
  bool Descend(const MeshTree& part, const RelativePose& X_PR, LeafPair&& touches,
               PruneTolerance&& prune_tolerance);

  const MeshTree* robot_;
  std::vector<PlacedBox> placed_;
  std::vector<std::uint32_t> placed_stamp_;
  std::vector<Eigen::Vector3d> transformed_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::vector<std::pair<std::int32_t, std::int32_t>> stack_;
  ContactHint last_contact_;  ///< the leaf pair that ended the last Descend
};

}  // namespace nudge::collision

#pragma once
// The planner's Extend step (the paper's section II.C step 3 and section III.D), on the
// motion check of the collision layer (CollisionChecker::CheckMotion, which returns the
// last free configuration and the parts touched at the first contact). Three kinds
// (PlannerOptions::extend): kStandard moves every DOF at once; kManhattan (Algorithm 1,
// after the ML-RRT) the robot alone, then the active parts it touched; kManhattanWithRobot
// (Algorithm 2) the same with the robot moving along in the second motion. The switches of
// core/plan/search_tuning.h add translations and pushes when a motion is blocked.
//
// Contract: every motion is first cut to `range` (ConfigSpace::Distance); a motion that
// reaches its target adds the target, one that stops at a contact adds the last free
// configuration when it differs from the node. Every edge added is valid as the path will
// traverse it, checked by CheckMotion in path order (in a backward tree child -> via ->
// parent, core/plan/search_tree.h). An Extender owns no tree; it keeps a copy of the space
// and uses one checker (not thread-safe: one Extender and one checker per thread). The
// steps of each kind, and when an edge cut at a contact needs no second check:
// docs/algorithms.md, "The Extend step".

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/scene/planner_options.h"
#include "core/plan/search_tree.h"
#include "core/plan/search_tuning.h"

namespace nudge {

/// Collision work done, for PlanCounters.
struct ExtendCounters {
  std::uint64_t collision_checks = 0;  ///< poses queried by the motion checks
  std::uint64_t motion_checks = 0;     ///< CheckMotion calls
};

struct ExtendResult {
  int added = 0;         ///< nodes added, the last `added` indices of the tree
  std::size_t last = 0;  ///< the last node added, or the node extended when none was
};

class Extender {
 public:
  /// Most times an edge ending at a last free configuration is cut again
  /// (docs/algorithms.md, "The Extend step").
  static constexpr int kMaxCuts = 4;

  /// range > 0 in the metric's units; resolution > 0 in scene units (CheckMotion's);
  /// aborts otherwise. The checker must have been built from the scene of `space`.
  /// push_centres: SearchTuning::push_centres when push_away is on (one per active part),
  /// else empty (no push); any other length aborts.
  Extender(const ConfigSpace& space, CollisionChecker& checker, ExtendKind kind, double range,
           double resolution, bool translate_when_blocked = false,
           std::vector<Eigen::Vector3d> push_centres = {}, bool slide_when_blocked = false);

  /// One extend step from node `node` of `tree` towards `shot` (a configuration of the
  /// space, not a reference into `tree`, whose nodes move when it grows); adds 0 to 3
  /// nodes, more with the tuning (robot, translation, obstacles, up to PartCount() pushed
  /// motions, a slide, onward).
  ExtendResult Extend(SearchTree& tree, std::size_t node, const Configuration& shot);

  /// Adds `child` under `parent` if the edge is valid as the path traverses it (forward:
  /// parent -> child; backward: child -> via -> parent), checking it unless
  /// `checked_as_edge` says that CheckMotion(parent, child) already answered free (forward
  /// trees only). A forward edge that fails is cut at its last free configuration (up to
  /// kMaxCuts times). `child` must be collision-free. Returns the new node, or nullopt.
  std::optional<std::size_t> AddEdge(SearchTree& tree, std::size_t parent, Configuration child,
                                     bool checked_as_edge);

  /// The path segment from -> to checked with CheckMotion at this extender's resolution and
  /// the space's interpolation, counted.
  MotionCheck CheckSegment(const Configuration& from, const Configuration& to);

  /// `towards`, or the configuration `range` along the interpolation from `from` to it when
  /// it is farther (ConfigSpace::Distance).
  void Steer(const Configuration& from, const Configuration& towards, Configuration& out) const;

  /// The axes SearchTuning::slide_when_blocked slides along, as a rotation of the robot's
  /// frame: the identity (the frame's own axes) unless set; the planner sets the inverse of
  /// SearchTuning::shape_alignment, the robot's shape axes (core/plan/shape_alignment.h).
  void SetSlideFrame(const Eigen::Quaterniond& frame) { slide_frame_ = frame.normalized(); }

  const ExtendCounters& Counters() const { return counters_; }
  const ConfigSpace& Space() const { return space_; }
  CollisionChecker& Checker() { return checker_; }
  ExtendKind Kind() const { return kind_; }
  double Range() const { return range_; }
  double Resolution() const { return resolution_; }

 private:
  /// Adds the edge a motion from `parent` towards `target` (answer `check`) gives: the
  /// target if it was reached, else the last free configuration if it differs from the
  /// parent. Returns the new node.
  std::optional<std::size_t> AddMotion(SearchTree& tree, std::size_t parent,
                                       const Configuration& target, const MotionCheck& check);
  /// Steers from node `from` towards `towards` (cut to range), checks the motion and adds
  /// what of it is free (AddMotion); result.last becomes the node added. Returns the check,
  /// or nullopt when the steered target is `from` itself (nothing to move).
  std::optional<MotionCheck> Move(SearchTree& tree, std::size_t from, const Configuration& towards,
                                  ExtendResult& result);
  /// SearchTuning::push_away from node result.last, in rounds: the parts that stopped the
  /// last motion (first `touched`, scene indices) and were not pushed yet go to play * u,
  /// the robot (with_robot) towards aim's pose, until a motion is free or touches a passive
  /// part; when every part that stopped it was pushed already, the robot slides away from
  /// them once and (with_robot) goes onward along the motion at the slide's lateral
  /// position, and the push ends.
  void Push(SearchTree& tree, const Configuration& aim, const std::vector<std::size_t>& touched,
            bool with_robot, ExtendResult& result);
  /// SearchTuning::slide_when_blocked from node result.last: the robot's remaining
  /// translation towards aim's position, in the robot's own frame, one axis at a time
  /// (largest component first), rotation held, the node's offsets kept. Returns the
  /// contacts of the last axis motion when active parts alone stopped it (then `axis_aim`
  /// holds that motion's target with aim's offsets, for the obstacle step), else none.
  ContactSet Slide(SearchTree& tree, const Configuration& aim, ExtendResult& result,
                   Configuration& axis_aim);
  /// u of SearchTuning::push_away for offset `offset_index`: the unit vector from
  /// robot_position to the part's push centre, its component along `motion` (unit or zero)
  /// removed unless that leaves nothing; nullopt when the two points coincide.
  std::optional<Eigen::Vector3d> AwayFrom(std::size_t offset_index,
                                          const Eigen::Vector3d& robot_position,
                                          const Eigen::Vector3d& motion) const;

  ConfigSpace space_;
  CollisionChecker& checker_;
  ExtendKind kind_;
  bool translate_when_blocked_;
  bool slide_when_blocked_;
  std::vector<Eigen::Vector3d> push_centres_;
  double range_;
  double resolution_;
  ObstacleInterpolation mode_;
  ExtendCounters counters_;
  Eigen::Quaterniond slide_frame_ = Eigen::Quaterniond::Identity();
  // Scratch buffers, reused across calls (their offset vectors keep their capacity).
  Configuration merged_, target_, held_, pushed_, axis_aim_;
};

}  // namespace nudge

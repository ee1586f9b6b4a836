#pragma once
// Retraction of a blocked extend along the free boundary (PlannerOptions::retraction, beyond
// the paper; after Zhang and Manocha: "An efficient retraction-based RRT planner", ICRA 2008).
// When an extend towards a shot stops at a contact, RRT's next shot most likely pulls some
// other node: in a narrow passage that needs the robot to turn and move at once (the alpha
// puzzle's twist) the node at the contact, which is the one inside the passage, rarely gets
// another try. The retraction walks from that node along the boundary of the free space
// towards the shot: a randomised descent on the robot's distance to the shot (ConfigSpace::
// RobotDistance) over free poses near the node.
//
// One walk: from node n (the robot's pose and the node's offsets, held), up to kSteps steps.
// A step draws kCandidates poses near n: half of them n moved towards the shot by h (the
// robot distance) and then perturbed, half n perturbed only; a perturbation moves the
// position uniformly in a ball of radius h/2 and turns the robot about its centre (the
// centre of its mesh's box, not its reference point: CAD and OMPL.app robots often have
// their origin far from the body, and a turn about the origin sweeps the body sideways) by a
// rotation vector uniform in the ball of radius h / (2 r), r the robot's radius about that
// centre; no robot point moves more than about h. The free candidates (the collision checker
// at that pose) are tried nearest the shot first, and the first whose motion from n is free
// (CheckMotion, Extender::AddEdge) becomes the next node, if it is nearer the shot than n.
// A step that finds none halves h, one that moves doubles it (up to where it started); the
// walk ends when h falls below kLeastStep x the motion check's resolution, after kSteps
// steps, or when it reaches the shot. h starts at kStartStep x r, at least twice the
// resolution.
//
// Contract: every edge added is checked as the path traverses it (forward: node -> next by
// CheckMotion; backward: next -> node, Extender::AddEdge's backward check); the walk adds
// nodes to `tree` only. Deterministic in the Rng's stream.

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"
#include "core/plan/extend.h"
#include "core/plan/search_tree.h"
#include "core/plan/search_tuning.h"
#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/util/rng.h"

namespace nudge {

/// Turns the walk on in `tuning` for a robot of mesh `robot` (its frame): the centre of the
/// mesh's box (the origin for an empty mesh) and the robot's radius about it.
void TuneRetraction(SearchTuning& tuning, const TriangleMesh& robot);

class Retraction {
 public:
  static constexpr int kSteps = 12;           ///< walk steps at most
  static constexpr int kCandidates = 8;       ///< poses drawn per step
  static constexpr double kStartStep = 0.05;  ///< first step length, x the robot's radius r
  static constexpr double kLeastStep = 0.25;  ///< the walk ends below this x the resolution

  /// robot_centre: the centre of the robot's mesh box in its own frame; centre_radius > 0:
  /// the robot's radius about it (aborts otherwise).
  Retraction(const ConfigSpace& space, const Eigen::Vector3d& robot_centre, double centre_radius);

  /// A walk from node `node` of the forward tree `tree` towards `shot` (above). Returns the
  /// nodes added (0 when no step got nearer); `last` gets the last one, else `node`. Adds
  /// the collision queries of the candidates to `checks` (the motion checks count in the
  /// extender's counters).
  int Walk(Extender& extender, SearchTree& tree, std::size_t node, const Configuration& shot,
           Rng& rng, std::uint64_t& checks, std::size_t& last) const;

  /// q turned by the rotation vector `turn` (world frame) about the robot's centre and moved
  /// by `move`: the robot's centre ends at its old place plus `move`.
  Configuration TurnedAboutCentre(const Configuration& q, const Eigen::Vector3d& turn,
                                  const Eigen::Vector3d& move) const;

 private:
  Configuration Candidate(Rng& rng, const Configuration& from, const Configuration& towards,
                          double h, bool drift) const;

  ConfigSpace space_;
  Eigen::Vector3d centre_;
  double radius_;
};

}  // namespace nudge

#pragma once
// Enhancements of the tree search that go past the paper (issue 4: "this issue also goes
// past it"; every enhancement switchable). All are on by default; with all off the
// search is exactly the paper's (sections II and III) with the extensions PlannerOptions
// names (bidirectional, threads). The switches live in PlannerOptions
// (translate_when_blocked, goal_connect, push_away, slide_when_blocked: YAML keys and
// --[no-]translate-when-blocked, --[no-]goal-connect, --[no-]push-away,
// --[no-]slide-when-blocked); Plan() hands them
// to the tree search as this struct. (The rotation sampler, the other enhancement beyond
// the paper, belongs to the Shoot step: core/plan/rotation_sampler.h.)

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace nudge {

struct SearchTuning {
  /// Manhattan extends (Algorithms 1 and 2): when the robot's motion towards
  /// m(node, shot, PT) stops at a contact that touches a passive part, and the shot's
  /// rotation differs from the node's, the robot's translation alone is tried next: from
  /// the node reached, towards the shot's position with the rotation held. The obstacle
  /// step that may follow (lines 8-14) then aims at that translated shot. Why: a uniformly
  /// drawn rotation is almost never one a tight passage admits, so the full motion towards
  /// it stops at once, while sliding at the current rotation (along a channel, sideways
  /// in it, through a hole the robot is aligned with) is often free. This is the paper's
  /// decoupling idea (section III.D) applied to the robot's own DOFs.
  bool translate_when_blocked = true;
  /// One tree: after every extend that added nodes, and once from the start, the last node
  /// is extended greedily towards a goal-region shot (the goal's robot pose, offsets drawn
  /// by the obstacle sampler, one draw per connection): extend steps, each from the node the
  /// previous one added, until one adds nothing, ends no closer to the goal than the
  /// closest step before it, or the goal is reached. Why: a goal-biased
  /// shot always picks the node nearest the goal, which in a narrow entrance is often one
  /// the entrance blocks (turned, but nearer), so the aligned nodes behind it never get
  /// their turn; connecting every new node gives each one its goal attempt.
  bool goal_connect = true;
  /// Manhattan extends, the obstacle step (Algorithm 1/2 lines 8-14): when the motion
  /// towards the shot's offsets is stopped again by active parts only (the drawn offsets
  /// did not clear the robot), one more motion is tried from the node reached, with each
  /// part touched (first or then) pushed away from the robot by its whole play: offset
  /// play * u, u the unit vector from the robot's reference point to the part's centre
  /// (push_centres) with its component along the robot's motion (the aimed position minus
  /// the node's at the first push) removed. When that motion is stopped by other active
  /// parts only (met further along), those are pushed in turn from the node it reached, and
  /// so on, each part pushed once. When it is stopped by active parts only, all of them
  /// pushed already (at the end of their play they still block), the robot slides from the
  /// node reached away from them (minus the sum of their unit vectors, up to its bounding
  /// radius, clamped to the bounds, rotation and offsets held) until something stops it,
  /// and then (Algorithm 2 only) goes on from the slid node, the parts pushed and the
  /// rotation held, along the motion at the slid node's lateral position (instead of aiming
  /// back at the aimed position, which pulled the robot back into the parts); that ends
  /// the push: one slide per extend, later extends start again with the paper's step and
  /// aim at the shot itself. Only a fallback: the paper's step runs first, unchanged.
  /// Why the rounds: pushed past one part, the robot meets the next one further along;
  /// ending the push there, and sliding away from the part already passed, made pins-8
  /// take three tree iterations and 10,746 collision checks (pins-1: 674); in rounds it is
  /// one greedy connection of about 2,900 checks, the length of the channel at the
  /// resolution. Why at all: a
  /// part that binds needs an offset of nearly its whole play in one direction, which a
  /// uniform draw in the ball rarely gives (pin-8 of pins-8 needs 2.25 of 3 mm towards its
  /// wall, about 4 % of the ball; rotate-slot's tab 1 to 2 of 2 mm, under 5 %); every
  /// greedy connection (goal_connect) stops at the first part its one draw does not clear,
  /// so a run down a channel of k parts succeeded with probability p^k. Pushed out of the
  /// way, the part clears whenever the robot keeps a little to the other side (pin-7 and
  /// pin-8 need the robot off the channel's axis: the slide), and the displacement
  /// minimisation afterwards shrinks the offsets to what the path needs.
  bool push_away = true;
  /// The world centre (of the bounding box at rest) of each active part, in offset order;
  /// push_away acts only when this has one entry per active part (Plan() fills it).
  std::vector<Eigen::Vector3d> push_centres;
  /// Manhattan extends: when the robot's motion (and the translation of translate_when_blocked,
  /// if it ran) is still stopped by a passive part, the rest of the way to the aimed position
  /// is tried along the robot's own axes, one at a time, largest share first, from wherever
  /// the previous axis motion got to (rotation held, the node's offsets kept). When active
  /// parts alone stop an axis motion, the obstacle step (and push_away) aims at that axis
  /// motion. Why: in a tight channel (the bundled channels and tubes leave 0.5 mm per side)
  /// a motion towards a uniformly drawn position drifts sideways into the wall within
  /// clearance / tan(angle) of travel, so the tree crept along a channel by about a
  /// millimetre per successful extend (channel-bends at main: 105,000 iterations for 821
  /// nodes, 40 collision checks per iteration, most extends adding nothing). A robot that fits
  /// a passage tightly is aligned with it, so the passage runs along one of its own axes; the
  /// motion along that axis is free to the next bend. The same decomposition of a motion into
  /// per-DOF moves is the paper's (section III.D) for the obstacles.
  bool slide_when_blocked = true;
  /// The world box at rest of each active part, in offset order: with one entry per active
  /// part, parts the tree cannot reach yet keep offset zero in the shots
  /// (core/plan/part_reach.h; Plan() fills it). Not a switch: it loses no path (see there).
  std::vector<Aabb> part_boxes;
  /// PlannerOptions::retraction (core/plan/retraction.h): the centre of the robot's mesh box in
  /// its own frame and the robot's radius about it (Plan() fills both); the walk runs only
  /// with retraction on and a radius > 0.
  bool retraction = false;
  Eigen::Vector3d robot_centre = Eigen::Vector3d::Zero();
  double robot_centre_radius = 0.0;
  /// PlannerOptions::shape_aligned_rotations: the robot frame's rotation S that lines its
  /// shape's axes up with the frame's (core/plan/shape_alignment.h); the planner adds the
  /// start's and goal's rotations times S to the aligned rotations. nullopt: none (option
  /// off, the uniform rotation sampler, or a shape aligned with its frame). Plan() fills it.
  std::optional<Eigen::Quaterniond> shape_alignment{};

  /// All off: the paper's search.
  static SearchTuning Paper() { return SearchTuning{false, false, false, {}, false, {}}; }
};

}  // namespace nudge

#pragma once
// Enhancements of the tree search that go past the paper (issue 4: "this issue also goes
// past it"; every enhancement switchable). Both are on by default; with both off the
// search is exactly the paper's (sections II and III) with the extensions PlannerOptions
// names (bidirectional, threads). The switches live in PlannerOptions
// (translate_when_blocked, goal_connect: YAML keys and --[no-]translate-when-blocked,
// --[no-]goal-connect); Plan() hands them to the tree search as this struct.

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
  /// previous one added, until one adds nothing or the goal is reached. Why: a goal-biased
  /// shot always picks the node nearest the goal, which in a narrow entrance is often one
  /// the entrance blocks (turned, but nearer), so the aligned nodes behind it never get
  /// their turn; connecting every new node gives each one its goal attempt.
  bool goal_connect = true;

  /// Both off: the paper's search.
  static SearchTuning Paper() { return SearchTuning{false, false}; }
};

}  // namespace nudge

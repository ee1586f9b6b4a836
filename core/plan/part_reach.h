#pragma once
// Which active parts a search can touch yet (issue 21: "active parts far from every path
// cost nothing"). With every part of a big assembly a suspect, most active parts lie far
// from wherever the tree goes; drawing an offset for each of them on every shot cost CPU
// (25 -> 84 us per iteration with 50 far suspects, nudge-bench suspects) and, worse, gave
// the nearest-neighbour structure 3 random dimensions per far part to split on.
//
// A part is *awake* once the tree could touch it: some node's robot reference point lies
// within `reach` of the part's box at rest grown by its play (reach: the robot's bounding
// radius plus the longest motion of one extend, so any robot point of the next motion
// from that node stays within it), or the part's grown box overlaps an awake part's grown
// box (an awake part may push it). An asleep part's offset is held at zero by the state
// sampler (core/plan/state_sampler.h): no draw, no random dimension. This loses nothing:
// the robot's motion is still checked against the part at rest, and a motion stopped by
// it leaves a node near it, which wakes it for the next shot. Deterministic: the awake set
// is a function of the tree's nodes in insertion order.
//
// Contract as StateSampler's tree box: pass the same tree's nodes on every Update, only
// ever appended (a shorter span is a new tree: everything asleep again, then updated).

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/space/configuration.h"

namespace nudge {

class PartReach {
 public:
  /// No parts known: every part awake (Awake answers true for any index).
  PartReach() = default;
  /// `part_boxes` and `plays`: each active part's world box at rest and play, in offset
  /// order (an empty box: always awake); `reach` >= 0 as the header says.
  PartReach(std::vector<Aabb> part_boxes, std::vector<double> plays, double reach);

  /// Takes the nodes added since the last call into account.
  void Update(std::span<const Configuration> tree);
  bool Awake(std::size_t part) const { return awake_.empty() || awake_[part]; }
  std::size_t AwakeCount() const;

 private:
  void Wake(std::size_t part);

  std::vector<Aabb> grown_;  ///< each part's box grown by its play
  std::vector<bool> awake_;
  std::vector<std::size_t> asleep_;  ///< indices still asleep
  double reach_ = 0.0;
  std::size_t seen_ = 0;
};

}  // namespace nudge

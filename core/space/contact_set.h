#pragma once
// Which parts the robot touches at one configuration: indices into Scene::parts, split into
// passive parts (play 0) and active parts (play > 0), each list ascending and without
// repeats. A plain value returned by CollisionChecker (core/space/collision_checker.h).

#include <cstddef>
#include <vector>

namespace nudge {

struct ContactSet {
  std::vector<std::size_t> passive;  ///< indices into Scene::parts of touched passive parts
  std::vector<std::size_t> active;   ///< indices into Scene::parts of touched active parts

  bool Empty() const { return passive.empty() && active.empty(); }
  bool TouchesPassive() const { return !passive.empty(); }
  /// True when something is touched and every touched part is active (the paper's
  /// L_C subset of SO, the case where the Manhattan extend moves the obstacles).
  bool OnlyActive() const { return passive.empty() && !active.empty(); }
  std::size_t Size() const { return passive.size() + active.size(); }
  friend bool operator==(const ContactSet&, const ContactSet&) = default;
};

}  // namespace nudge

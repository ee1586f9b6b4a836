#pragma once
// One tree search of the teleportation planner (Ferré, Laumond, Arechavaleta, Esteves:
// "'Teleportation'-Based Motion Planner for Design Error Analysis", sections II.C and III):
// an RRT whose iteration is Shoot (core/plan/state_sampler.h), Pick (nearest node under the
// weighted metric, core/plan/nearest_neighbors.h) and Extend (core/plan/extend.h), or with
// PlannerOptions::bidirectional a tree from the start and one from the goal grown in turn
// (RRT-Connect style). One thread, one seeded Rng, one checker; core/plan/planner.h runs
// several of these for --threads and prepares the start and goal.
//
// The goal. The problem asks for the robot at its goal pose; the parts' offsets there are
// free within their balls. So:
// - a goal-biased shot (probability goal_bias) is the goal *region*: the goal's robot pose
//   with offsets drawn by the obstacle sampler (a shot with the goal's fixed offsets would
//   never push a part out of the way, since the touched parts take the shot's offsets);
// - the goal configuration G of the returned path is `goal` as given (offsets zero, or
//   the clearing offsets core/plan/planner.h found); the search is solved when a node equal to
//   G joins the tree through a valid edge;
// - reaching the goal (one tree): every new node x with RobotDistance(x, G) <= range
//   (and the start) tries the robot alone to the goal pose, x's offsets held
//   (x -> (goal pose, x's offsets)), then the parts jump to G's offsets with the robot at
//   rest ((goal pose, x's offsets) -> G, which with teleportation checks only G, free by
//   construction); each segment is checked by CheckMotion in path order and added as an
//   edge;
// - goal connection (SearchTuning::goal_connect, one tree): once from the start and after
//   every extend that added nodes, the last node is extended greedily towards a goal-region
//   shot (one draw per connection): extend steps, each from the node the previous one
//   added, until one adds nothing; every node added tries to reach the goal as above.
//
// Bidirectional. The start tree is a forward tree, the goal tree a backward tree
// (core/plan/search_tree.h): it grows exactly like a start tree rooted at G, and the path runs
// its edges child -> via -> parent, each segment checked in that order before the child is
// added. Each iteration extends one tree (alternating, the start tree first) towards a
// shot (biased towards the other root's robot pose), and then, if a node x was added, the
// other tree greedily towards x: extend steps from its node nearest x, each from the node
// the previous one added, until none is added or a node y reaches x's robot pose. Then x
// and y are joined by the segment s -> g (s the start-tree node of the two, g the
// goal-tree node), checked by CheckMotion in path order: with teleportation the robot
// stands still and the parts jump to g's offsets, so only g is checked, and g is free; with
// linear obstacle interpolation the parts slide with the robot at rest. A connecting motion
// is valid exactly when that check answers free; the joined path is then
// root -> ... -> s -> g -> [via] -> ... -> G, every segment checked in path order.
//
// Determinism: given the space, options, tuning, start, goal, range, resolution and seed,
// the path is a function of the seed alone (the checker's answers are exact and
// deterministic, the Rng's streams fixed); the stop condition (with its cancel flag) only
// decides when the search gives up.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/plan/extend.h"
#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/util/rng.h"
#include "core/plan/search_tree.h"
#include "core/plan/search_tuning.h"
#include "core/plan/state_sampler.h"
#include "core/space/stop_condition.h"

namespace nudge {

/// What a running search reports after every iteration.
struct SearchSnapshot {
  std::uint64_t iterations = 0;
  std::uint64_t nodes = 0;
  /// ConfigSpace::RobotDistance from the goal to the start tree's nearest node (robot-wise).
  double distance_to_goal = 0.0;
};
using SearchObserver = std::function<void(const SearchSnapshot&)>;

/// The result of one search (PlanResult without the seed, thread and message).
struct SearchOutcome {
  /// kSolved; kTimeout / kNodeLimit / kInterrupted from the stop condition (or
  /// options.max_iterations / options.max_nodes); kInterrupted also when its cancel flag
  /// (StopCondition::WithCancel) was raised.
  PlanStatus status = PlanStatus::kTimeout;
  Path path;               ///< start to goal when solved
  PlanCounters counters;   ///< time_s: this search's wall-clock time
};

class RrtPlanner {
 public:
  /// `start` and `goal` must satisfy the space and be collision-free (core/plan/planner.h
  /// prepares them). range > 0 (metric units), resolution > 0 (scene units). The checker
  /// must have been built from the scene of `space` and is used by this search only.
  RrtPlanner(const ConfigSpace& space, const PlannerOptions& options, CollisionChecker& checker,
             const Configuration& start, const Configuration& goal, double range,
             double resolution, std::uint64_t seed, const SearchTuning& tuning = {});

  /// Searches until solved, `stop` says so (its interrupt, or its cancel flag:
  /// StopCondition::WithCancel, gives kInterrupted), or options.max_iterations or
  /// options.max_nodes (kNodeLimit; checked before each iteration, which adds at most a few
  /// hundred nodes) is reached. Iterations and nodes given to `stop` are this search's.
  /// Call once.
  SearchOutcome Run(const StopCondition& stop, const SearchObserver& observer = {});

  /// The trees after Run (one, or start and goal tree), for tests and diagnostics.
  const std::vector<SearchTree>& Trees() const { return trees_; }

 private:
  Configuration Shoot(std::size_t tree);
  /// Goal connection from node x of the (single) tree; the index of G when it joined.
  std::optional<std::size_t> TryReachGoal(std::size_t x);
  /// TryReachGoal for the last `count` nodes of the single tree.
  std::optional<std::size_t> TryReachGoalFromNew(std::size_t count);
  /// SearchTuning::goal_connect from node x of the single tree.
  std::optional<std::size_t> ConnectToGoal(std::size_t x);
  /// Greedy extension of tree `grow` towards node x of the other tree; true when joined
  /// (the path is then stored in path_).
  bool Connect(std::size_t grow, std::size_t x);
  /// Joins start-tree node s and goal-tree node g if the segment s -> g is free.
  bool Join(std::size_t s, std::size_t g);
  void NoteNewNodes(std::size_t tree, std::size_t count);
  std::uint64_t NodeCount() const;

  ConfigSpace space_;
  PlannerOptions options_;
  SearchTuning tuning_;
  Configuration start_, goal_;
  double range_;
  Rng rng_;
  Extender extender_;
  std::vector<SearchTree> trees_;       ///< [0] start tree (forward), [1] goal tree (backward)
  std::vector<StateSampler> samplers_;  ///< one per tree (the neighbourhood box is per tree)
  double distance_to_goal_ = 0.0;
  Path path_;
  bool ran_ = false;
};

}  // namespace nudge

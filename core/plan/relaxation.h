#pragma once
// Relaxed searches before the real one (PlannerOptions::relaxation; after Bayazit, Xie and
// Amato's iterative relaxation of constraints, IROS 2005). A narrow passage that the real
// robot almost never finds by sampling is wide for a thinner robot: the search with the
// robot eroded by d0 (core/geometry/mesh_erosion.h) finds a path quickly; that path,
// shortcut, guides the search with a robot eroded a step less: both trees are first grown
// along it as far as its motions are free for that robot, and half of the shots are drawn
// near the stretch between (core/plan/path_guide.h, at a deviation of two steps). That search's
// path guides the next, and the last one's guides the search with the real robot, which
// alone decides what is reported. Each relaxed search is bounded by kLevelIterations (so the
// searches, and the path, stay a function of the seed); one that does not solve leaves the
// guide as it was.
//
// d0 is kFirstErosionShare of 2 V / A of the robot's mesh (a tube's radius, a plate's
// thickness: core/geometry/mesh_erosion.h), a scale of the robot, never of a scene.
//
// Cost: each relaxed search builds the scene's collision geometry anew for its robot
// (CollisionChecker::ForScene), every part's included: on a large assembly that is eight
// builds of its trees before the real search. Measured mixed, so off by default
// (docs/planning.md, "Relaxation: a thinner robot first").

#include <cstdint>
#include <optional>
#include <vector>

#include "core/plan/path_guide.h"
#include "core/plan/search_tuning.h"
#include "core/scene/planner_options.h"
#include "core/scene/removal_goal.h"
#include "core/scene/scene.h"
#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/plan_result.h"
#include "core/space/stop_condition.h"

namespace nudge {

inline constexpr double kFirstErosionShare = 0.25;
inline constexpr int kRelaxationLevels = 8;
/// The guide's deviation, in erosion steps: the next robot is thicker by one step, so its
/// passage lies about that far from the path, either side.
inline constexpr double kGuideSigmaPerStep = 2.0;
inline constexpr std::uint64_t kLevelIterations = 25'000;
/// Share of the non-goal-biased shots drawn from the guide.
inline constexpr double kGuideShare = 0.5;

/// The erosions of the relaxed searches, thinnest robot first: d0 (K - k) / K for k = 0 ..
/// K - 1, K = kRelaxationLevels (steps of d0 / K: a passage that a halving of the erosion
/// closes was not found again by the guided search, docs/planning.md); empty for a robot
/// mesh without volume. `twice_volume_over_area`: the robot mesh's (core/geometry/mesh_erosion.h).
std::vector<double> RelaxationErosions(double twice_volume_over_area);

/// What the relaxed searches leave for the real one.
struct RelaxedGuide {
  std::optional<PathGuide> guide;  ///< from the last relaxed search that solved
  PlanCounters counters;           ///< of every relaxed search (time_s: their wall-clock time)
  int solved_levels = 0;
};

/// Runs the relaxed searches with the robot of `scene` eroded by each of RelaxationErosions,
/// each with a checker from checker.ForScene (none when it returns nullptr: no guide), the
/// start, goal, range, resolution and tuning of the real search and seed DeriveSeed(seed,
/// level + 1). Stops early when `stop` does, or when building a checker is stopped by the
/// checker's own stop (the deadline, the interrupt, another thread's win).
RelaxedGuide RunRelaxedSearches(const Scene& scene, const ConfigSpace& space, const PlannerOptions& options,
                                const CollisionChecker& checker, const Configuration& start,
                                const Configuration& goal, double range, double resolution, std::uint64_t seed,
                                const SearchTuning& tuning, const RemovalRegion* region, const StopCondition& stop);

}  // namespace nudge

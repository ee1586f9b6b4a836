#pragma once
// The teleportation planner's entry point (Ferré, Laumond, Arechavaleta, Esteves:
// "'Teleportation'-Based Motion Planner for Design Error Analysis"; sections II and III).
//
// Plan() searches a path for the robot in the configuration space of core/space/config_space.h
// with the settings of PlannerOptions (every enhancement of the paper switchable; see
// core/plan/rrt_planner.h for the tree search itself). With options.threads > 1 it runs
// independent trees with seeds DeriveSeed(options.seed, thread), the first solution
// winning; PlanResult::seed and ::thread name the winner, and rerunning with that seed and
// one thread reproduces its path.
//
// Plan() returns the raw path of the search; core/path/path_postprocess.h shortens it,
// minimises the displacements and re-verifies it.

#include <cstdint>
#include <functional>

#include "core/space/collision_checker.h"
#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "core/plan/search_tuning.h"
#include "core/space/stop_condition.h"

namespace nudge {

/// What a progress line shows (called from the planning thread(s), at most every 0.25 s of
/// the stop condition's clock, summed over the threads; must be cheap and thread-safe).
struct PlanProgress {
  std::uint64_t iterations = 0;
  std::uint64_t nodes = 0;
  double elapsed_s = 0.0;
  double distance_to_goal = 0.0;  ///< ConfigSpace::RobotDistance of the start-tree node nearest
                                  ///< the goal (robot-wise), least over the threads
};
using ProgressCallback = std::function<void(const PlanProgress&)>;

/// The resolution used when PlannerOptions::resolution is unset, in scene units: the
/// largest motion of any robot point between two checked poses (CheckMotion's bound),
///   min(R / 100, min over active parts of play / 10)
/// with R the robot's bounding radius. R / 100 keeps a rotating robot's far points within
/// 1 % of its size per step; play / 10 keeps the discretisation well below the
/// displacements the planner reports (the bundled scenes' minimal plays are 0.5 to 2.25 mm
/// with plays of 2 to 5 mm and clearances of 0.5 to 1 mm per side; the default is 0.2 to
/// 0.32 mm there, below every clearance and far below the 2.5 mm and thicker features).
/// Falls back to SceneSize / 1000 for a robot of radius 0. The commands refuse a
/// resolution, this one or a given one, too fine for the scene's longest motion
/// (core/analysis/motion_limits.h).
double DefaultResolution(const Scene& scene);

/// The range (longest motion of one extend step, in the metric's units) used when
/// PlannerOptions::range is unset: as OMPL's RRT, a fifth of the space's extent,
///   0.2 * sqrt(|bounds max - bounds min|^2 + (pi R)^2),
/// the bounds' diagonal combined with the longest arc of a rotation (the offsets' share is
/// left out: it is tiny under the default obstacle weight). Each step stops earlier at a
/// contact, so a long range costs only on free motions.
double DefaultRange(const Scene& scene);

/// Searches a path from scene.robot.start to scene.robot.goal (offsets zero at both ends,
/// or the clearing offsets found for a start/goal that touches active parts); with a removal
/// goal (scene.removal) to any pose of its region (RrtPlanner::SetGoalRegion). `checker`
/// must have been built from `scene`; it is used by the first thread and cloned for the
/// others. Stops when `stop` says so (its iteration and node limits apply to each thread's
/// search, as does options.max_iterations). Never throws on planning outcomes.
///
/// Start and goal: the robot at the pose with every offset zero. Outside the bounds, or
/// touching a passive part: kInvalidStart / kInvalidGoal, the message naming the parts.
/// Touching active parts: each gets the clearing offset of FindClearingOffset
/// (core/plan/play_clearance.h), or, when none is found, kInvalidStart / kInvalidGoal naming it.
///
/// Threads: thread t searches with seed DeriveSeed(options.seed, t) (with one thread:
/// options.seed itself) and its own checker (thread 0 the given one, the others clones);
/// the first thread to solve raises a flag that stops the others. PlanResult::seed and
/// ::thread name the winner; counters are summed over all threads; unsolved, the status is
/// thread 0's. The path of thread t equals that of a one-thread run with seed
/// DeriveSeed(options.seed, t).
///
/// Every segment of a returned path, checked with CheckMotion in path order at the
/// planner's resolution and interpolation, is free (core/plan/extend.h, core/plan/rrt_planner.h).
///
/// options.translate_when_blocked, options.goal_connect and options.push_away are the
/// enhancements of the search beyond the paper (core/plan/search_tuning.h; push_away's part
/// centres are the centres of the active parts' world bounding boxes at rest), and
/// options.rotation_sampler the Shoot step's (core/plan/rotation_sampler.h);
/// PlannerOptions::NaiveAugmentedRrt() turns them off.
PlanResult Plan(const Scene& scene, const PlannerOptions& options, CollisionChecker& checker,
                const StopCondition& stop, const ProgressCallback& progress = {});

}  // namespace nudge

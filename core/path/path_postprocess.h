#pragma once
// What happens to a raw path of the search (core/plan/planner.h) before it is reported:
//   0. the raw path is verified at the planner's resolution r (core/path/path_verifier.h);
//   0b. with a removal goal (scene.removal), the path is cut where it first enters the goal
//      region (core/path/region_trim.h): the last configuration may move within the region;
//   1. shortcutting of the robot path (core/path/path_shortcut.h), with an Rng seeded
//      DeriveSeed(seed, kPostProcessStream) from the run's (winning) seed;
//   2. displacement minimisation (core/path/displacement_minimiser.h); then every active part
//      still moved (largest |offset| above r) is offered to core/path/displacement_zeroing.h,
//      which moves the robot off it locally so that its offsets can all be 0 (kept only if
//      the path stays valid at r, checked at r / factor where it changed, and no other
//      part moves further); when one was zeroed, a second minimisation (its counts added
//      into `minimiser`), since the robot's new poses may let other offsets shrink;
//   3. re-verification at r / verification_factor (10 by default) and repair of the
//      segments that fail there (core/path/path_repair.h). Re-grown offsets grow back towards
//      the offsets before step 2.
// Steps 1 and 2 keep the path valid at r and run only when the raw path is; step 3 runs
// always. The path is verified (status kSolved, Verified()) only when the final verification
// at the finer resolution finds no defect; otherwise `failure` says why, naming the first
// defect (parts by name).
//
// Limits (core/util/work_budget.h). `stop` is the run's (its deadline and interrupt, as the
// search's StopCondition::Signal() has them): the time limit covers the search and this
// post-processing. Steps 1 and 2 only improve a valid path, so they stop early
// (`ended_early`; the path stays valid at r, shorter or with smaller displacements than the
// raw one but not as short or as small as it would get) once the time left is less than
// the reserve for step 3, factor times the time step 0 took (the fine verification checks
// about factor times as many poses as step 0 on a path no longer than the raw one); or
// once steps 1 and 2 together made `max_motion_checks` motion checks (deterministic, for
// tests and reproducible runs; the zeroing and the second minimisation count in step 2). Step 3, verification and repair, always runs: a path is
// reported only once verified at the finer resolution. The deadline is still hard: a
// verification the checker's stop cuts short (MotionCheck::cut_short; the commands give
// the checker the run's deadline and interrupt, CollisionChecker::SetStop) leaves the path
// unverified, status kTimeout: never solved.
//
// Deterministic for a given input, seed and options (with a deadline: as long as it is
// not reached). An interrupt stops every step at its next check; the result then has
// status kInterrupted and is not verified.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/path/displacement_minimiser.h"
#include "core/path/displacement_zeroing.h"
#include "core/path/path_repair.h"
#include "core/path/path_shortcut.h"
#include "core/path/path_verifier.h"
#include "core/path/region_trim.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"
#include "core/scene/scene.h"
#include "core/util/work_budget.h"

namespace nudge {

/// The DeriveSeed index of the post-processing's random stream (threads use 0, 1, ...).
inline constexpr std::uint64_t kPostProcessStream = 0x706f7374ull;  // "post"

struct PostProcessOptions {
  bool shortcut = true;
  bool minimise = true;
  /// Step 2's zeroing of the parts still moved (only with `minimise`).
  bool zero_displacements = true;
  int verification_factor = 10;  ///< >= 1
  ShortcutOptions shortcut_options;
  MinimiserOptions minimiser_options;
  /// Its fine_resolution is set to r / factor when <= 0.
  ZeroingOptions zeroing_options;
  /// The penetration-depth analyser for the scene (its escape directions are candidate
  /// pushes of the zeroing), asked at most once, only when a part is still moved after the
  /// minimisation; empty or null: none (the zeroing works without it).
  std::function<PenetrationDepthAnalyser*()> analyser;
  RepairOptions repair_options;
  /// The run's deadline and interrupt (e.g. StopCondition::Signal()); by default none.
  StopSignal stop;
  /// Motion checks steps 1 and 2 may make together; nullopt: no such budget.
  std::optional<std::uint64_t> max_motion_checks;
};

struct PostProcessResult {
  Path path;                   ///< the processed path (the raw one when steps were skipped)
  bool raw_valid = false;      ///< the raw path passed verification at r
  /// How it ended, the one record of it: kSolved when the final path passed verification
  /// at r / factor; kInterrupted when the interrupt stopped a step; kTimeout when the
  /// checker's stop cut a verification short at the deadline (see the header comment);
  /// else kUnverified (`failure` says why).
  PlanStatus status = PlanStatus::kUnverified;
  /// Steps 1 and 2 stopped early for the deadline or the check budget (the path is still
  /// valid at r, and verified as always by step 3): WorkBudget::EndedEarly().
  bool ended_early = false;
  std::string failure;         ///< why not verified; empty when verified
  double resolution = 0.0;               ///< r
  double verification_resolution = 0.0;  ///< r / factor
  int verification_factor = 10;
  std::size_t raw_waypoints = 0;
  PathVerification raw_verification;     ///< step 0
  RegionTrimStats region_trim;  ///< step 0b (removal goals only)
  ShortcutStats shortcut;
  MinimiserStats minimiser;   ///< both minimisations of step 2
  ZeroingStats zeroing;       ///< step 2's zeroing
  double zeroing_time_s = 0.0;  ///< wall-clock of the zeroing and the second minimisation
  PathVerification first_fine_verification;  ///< step 3 before repair
  RepairStats repair;
  double time_s = 0.0;

  /// The final path passed verification at r / factor (report.json's
  /// postprocess.verification.passed).
  bool Verified() const { return status == PlanStatus::kSolved; }
};

/// Runs steps 0 to 3 on `raw` (see the header comment). `space` and `checker` must have
/// been built from `scene` with the run's options; `resolution` is the planner's
/// effective resolution (> 0).
PostProcessResult PostProcessPath(CollisionChecker& checker, const ConfigSpace& space,
                                  const Scene& scene, const Path& raw, double resolution,
                                  std::uint64_t seed, const PostProcessOptions& options = {});

/// The status of a run whose search ended with `search_status` and whose path, when
/// solved, was post-processed into `post` (null: not post-processed): the search's status
/// when it did not solve, else post->status, or kUnverified without post-processing.
/// ToString() of it is report.json's status.
PlanStatus FinalStatus(PlanStatus search_status, const PostProcessResult* post);

/// One line describing a defect ("segment 3 (configurations 3 to 4) touches housing, tab
/// at t = 0.42"), parts named from the scene.
std::string DescribeDefect(const PathDefect& defect, const Scene& scene);

}  // namespace nudge

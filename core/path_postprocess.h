#pragma once
// What happens to a raw path of the search (core/planner.h) before it is reported:
//   0. the raw path is verified at the planner's resolution r (core/path_verifier.h);
//   1. shortcutting of the robot path (core/path_shortcut.h), with an Rng seeded
//      DeriveSeed(seed, kPostProcessStream) from the run's (winning) seed;
//   2. displacement minimisation (core/displacement_minimiser.h);
//   3. re-verification at r / verification_factor (10 by default) and repair of the
//      segments that fail there (core/path_repair.h). Re-grown offsets grow back towards
//      the offsets before step 2.
// Steps 1 and 2 keep the path valid at r and run only when the raw path is; step 3 runs
// always. The path is `verified` (may be called solved) only when the final verification
// at the finer resolution finds no defect; otherwise `failure` says why, naming the first
// defect (parts by name).
//
// Deterministic for a given input, seed and options. An interrupt stops every step at its
// next check; the result is then `interrupted` and not verified.

#include <atomic>
#include <cstdint>
#include <string>

#include "core/collision_checker.h"
#include "core/config_space.h"
#include "core/displacement_minimiser.h"
#include "core/path_repair.h"
#include "core/path_shortcut.h"
#include "core/path_verifier.h"
#include "core/plan_result.h"
#include "core/scene.h"

namespace nudge {

/// The DeriveSeed index of the post-processing's random stream (threads use 0, 1, ...).
inline constexpr std::uint64_t kPostProcessStream = 0x706f7374ull;  // "post"

struct PostProcessOptions {
  bool shortcut = true;
  bool minimise = true;
  int verification_factor = 10;  ///< >= 1
  ShortcutOptions shortcut_options;
  MinimiserOptions minimiser_options;
  RepairOptions repair_options;
  const std::atomic<bool>* interrupt = nullptr;
};

struct PostProcessResult {
  Path path;                   ///< the processed path (the raw one when steps were skipped)
  bool raw_valid = false;      ///< the raw path passed verification at r
  bool verified = false;       ///< the final path passed verification at r / factor
  bool interrupted = false;
  std::string failure;         ///< why not verified; empty when verified
  double resolution = 0.0;               ///< r
  double verification_resolution = 0.0;  ///< r / factor
  int verification_factor = 10;
  std::size_t raw_waypoints = 0;
  PathVerification raw_verification;     ///< step 0
  ShortcutStats shortcut;
  MinimiserStats minimiser;
  PathVerification first_fine_verification;  ///< step 3 before repair
  RepairStats repair;
  double time_s = 0.0;
};

/// Runs steps 0 to 3 on `raw` (see the header comment). `space` and `checker` must have
/// been built from `scene` with the run's options; `resolution` is the planner's
/// effective resolution (> 0).
PostProcessResult PostProcessPath(CollisionChecker& checker, const ConfigSpace& space,
                                  const Scene& scene, const Path& raw, double resolution,
                                  std::uint64_t seed, const PostProcessOptions& options = {});

/// One line describing a defect ("segment 3 (configurations 3 to 4) touches housing, tab
/// at t = 0.42"), parts named from the scene.
std::string DescribeDefect(const PathDefect& defect, const Scene& scene);

}  // namespace nudge

#pragma once
// The result of one planning run as nudge reports it (report.json), shared by `nudge plan`
// and the later commands that run the planner (minimal-play search, studies, HTML
// reports): the settings, the outcome, the counters, the post-processed path and, for each
// active part, how far it had to move. The JSON schema is documented in README.md
// ("report.json"); ToJson writes every key on every run (null or zeros where a run did not
// get that far), so readers need no special cases.
//
// Status: "solved" only for a path that passed the re-verification at 10x finer
// resolution; a solution of the search that failed it and could not be repaired is
// "unverified" (exit code 1 like "timeout"); otherwise Plan()'s status (ToString of
// PlanStatus: "timeout", "invalid_start", "invalid_goal", "interrupted", "node_limit").
// An interrupt during post-processing makes it "interrupted".
//
// Timing fields (differ between identical runs): "time_s", "postprocess.time_s",
// "penetration_depth.time_s", "total_time_s". Everything else is a function of the scene, the options and the seed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/part_displacement.h"
#include "core/analysis/necessity_verdict.h"
#include "core/path/path_postprocess.h"
#include "core/analysis/penetration_analysis.h"
#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"

namespace nudge {

struct PlanReport {
  std::string nudge_version;       ///< NUDGE_VERSION
  std::string scene_file;          ///< as given on the command line
  std::string scene_name;
  Units units = Units::kUnspecified;
  std::string collision_backend;   ///< "bullet" | "fcl"
  std::string status;              ///< see the header comment
  std::string message;             ///< why the status (invalid start/goal, failed verification), or empty
  std::uint64_t seed = 0;          ///< the winning thread's seed: rerun with it and one thread
  std::uint64_t run_seed = 0;      ///< options.seed
  int thread = 0;                  ///< the winning thread
  /// The effective settings: resolution always set; range set when known.
  PlannerOptions planner;
  PlanCounters counters;           ///< of the search
  std::optional<PostProcessResult> postprocess;  ///< its path moved into `path`
  Path path;                       ///< empty unless status is "solved" or "unverified"
  double path_length = 0.0;        ///< RobotPathLength of `path`
  std::vector<std::string> part_names;  ///< active parts, offset order
  std::vector<PartDisplacement> parts;  ///< one per active part
  double total_time_s = 0.0;       ///< set by the caller: the whole command
  /// The penetration-depth post-pass over `path` (core/analysis/penetration_analysis.h), when it ran:
  /// parts[].penetration_depth (null when it did not run; PenetrationDepthJson).
  std::optional<PathPenetration> penetration;
  /// parts[].needed (core/solve/part_necessity.h: "needed" | "not_needed" plus the evidence under
  /// parts[].necessity), when the necessity test ran (`nudge plan --needed`); empty or one
  /// per active part. Null otherwise.
  std::vector<std::optional<PartNecessity>> necessity;
  /// parts[].min_play when a minimal-play search computed it (`nudge min-play`); empty or
  /// one per active part. Null otherwise.
  std::vector<std::optional<double>> min_play;
};

/// The report of a run. `effective` holds the options the run used, with its resolution
/// (and range, when known) filled in. `post` is the post-processing of result.path (only
/// when the search solved); its path becomes the report's.
PlanReport MakePlanReport(const Scene& scene, const PlannerOptions& effective,
                          const std::string& collision_backend, const PlanResult& result,
                          std::optional<PostProcessResult> post);

/// The status a report gives a run (see the header comment).
std::string ReportStatus(PlanStatus search_status, const PostProcessResult* post);

nlohmann::json ToJson(const PlanReport& report);
/// ToJson(report).dump(2) plus a final newline.
std::string ReportJsonText(const PlanReport& report);

/// The offset-order names of the active parts of a scene.
std::vector<std::string> ActivePartNames(const Scene& scene);

}  // namespace nudge

#pragma once
// A study's trials in OMPL's benchmark log format (what
// ompl::tools::Benchmark::saveResultsToStream writes in OMPL 1.5; grammar in OMPL's
// "benchmark" documentation, section "The benchmark logfile format"), so that
// ompl_benchmark_statistics.py builds its database from it and Planner Arena shows it.
//
// One experiment (named after the scene), one "planner" per (variant, play level) that has
// trials, named "nudge_<variant>_play<play>", in grid order. Common properties per
// planner: variant, play, and the variant's planner settings. Per run (trials in run
// order), the properties, sorted by name as OMPL sorts them:
//   collision checks INTEGER, correct solution strict BOOLEAN (verified at 10x finer
//   resolution), graph states INTEGER (nodes), iterations INTEGER, max displacement REAL,
//   motion checks INTEGER, nudge status INTEGER (the codes of NudgeStatusCode),
//   penetration depth lower REAL, penetration depth upper REAL (largest over the parts),
//   play REAL, run INTEGER, simplification time REAL (post-processing), solution length
//   REAL, solution segments INTEGER, solved BOOLEAN, time REAL (the search), total time
//   REAL.
// Values absent for a run (no solution) are empty fields; booleans are 0 or 1.
// The experiment properties (the grammar's `exp_property`: `name TYPE = value`, TYPE one of
// BOOLEAN, INTEGER, REAL, so no text): none for a pose goal; for a removal goal its region,
// goal_region BOOLEAN = 1, goal_any_direction BOOLEAN (1: `remove: {}`), goal_direction_x,
// _y, _z REAL (with a direction) and goal_margin REAL (the resolved margin, scene units).
// ompl_benchmark_statistics.py stores them as columns of its experiments table.

#include <string>
#include <vector>

#include "core/study/study_spec.h"
#include "core/study/study_trial_record.h"

namespace nudge {

struct OmplLogInfo {
  std::string host = "UNKNOWN";  ///< whitespace is replaced by '_'
  std::string date;              ///< ISO 8601 without spaces, e.g. 2026-12-13T05:45:32
  double total_time_s = 0.0;     ///< time spent collecting the data
};

/// 0 solved, 1 timeout, 2 node_limit, 3 unverified, 4 invalid_start, 5 invalid_goal,
/// 6 interrupted (7 is left for anything else, none today).
int NudgeStatusCode(PlanStatus status);

std::string OmplLogText(const StudySpec& spec, const std::vector<StudyTrialRecord>& trials, const OmplLogInfo& info);

}  // namespace nudge

#pragma once
// One finished trial of a study as it is stored: a line of DIR/trials.jsonl.
//
// Keys (every one on every line; null where a trial did not get that far):
//   play, variant, run, seed            the trial's identity (core/study/study_grid.h)
//   status                              as report.json's (core/analysis/plan_report.h): "solved"
//                                       only for a path verified at 10x finer resolution
//   search_status                       Plan()'s status
//   iterations, nodes, collision_checks, motion_checks   the search's counters
//   time_s                              the search's wall-clock time (what Table I shows)
//   postprocess_s, penetration_s, total_s   post-processing, PD post-pass, whole trial
//   winner_seed, winner_thread          the winning thread (rerun with that seed, 1 thread)
//   resolution, range                   the planner's effective values
//   path_configurations, path_length    of the post-processed path (0 when not solved)
//   message                             why invalid start/goal or unverified, else ""
//   parts: [{name, play, used_displacement, moved, pd_lower, pd_upper, pd_exact}]
//       one per active part (offset order): the largest |offset| the final path uses, and
//       the penetration-depth bracket of the post-pass (core/analysis/penetration_analysis.h;
//       null when the trial is not solved).
// The timing keys (time_s, postprocess_s, penetration_s, total_s) differ between reruns;
// everything else is a function of the scene, the study's arguments and the seed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/plan_status.h"

namespace nudge {

struct StudyTrialPart {
  std::string name;
  double play = 0.0;
  double used_displacement = 0.0;
  bool moved = false;
  std::optional<double> pd_lower;
  std::optional<double> pd_upper;
  std::optional<bool> pd_exact;
};

struct StudyTrialRecord {
  double play = 0.0;
  std::string variant;
  int run = 0;
  std::uint64_t seed = 0;
  PlanStatus status = PlanStatus::kTimeout;         ///< report.json's (ReportStatus)
  PlanStatus search_status = PlanStatus::kTimeout;  ///< Plan()'s
  std::uint64_t iterations = 0, nodes = 0, collision_checks = 0, motion_checks = 0;
  double time_s = 0.0;
  double postprocess_s = 0.0;
  double penetration_s = 0.0;
  double total_s = 0.0;
  std::uint64_t winner_seed = 0;
  int winner_thread = 0;
  double resolution = 0.0;
  double range = 0.0;
  std::size_t path_configurations = 0;
  double path_length = 0.0;
  std::string message;
  std::vector<StudyTrialPart> parts;

  bool Solved() const { return status == PlanStatus::kSolved; }
};

nlohmann::json ToJson(const StudyTrialRecord& record);
/// Throws std::invalid_argument naming the first missing or mistyped key (a status not
/// spelled as ToString spells one is mistyped).
StudyTrialRecord StudyTrialRecordFromJson(const nlohmann::json& j);
/// One line of trials.jsonl: the JSON on one line, with a final newline.
std::string TrialLine(const StudyTrialRecord& record);
/// The JSON without the timing keys (for comparing reruns).
nlohmann::json WithoutTiming(const StudyTrialRecord& record);

}  // namespace nudge

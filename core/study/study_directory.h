#pragma once
// A study's output folder DIR:
//   study.json     the arguments (core/study/study_spec.h)
//   trials.jsonl   the journal, one line per finished trial (core/study/study_journal.h)
//   summary.csv, summary.json, table.md   (core/study/study_tables.h)
//   *.png          charts, written by the caller's ChartWriter (render/ is not in core)
//   the OMPL log   where --ompl-log says (core/study/study_ompl_log.h)
// and merging shard folders into one (`nudge study merge`).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/study/study_aggregate.h"
#include "core/study/study_spec.h"
#include "core/study/study_trial_record.h"

namespace nudge {

inline constexpr const char* kStudyFile = "study.json";
inline constexpr const char* kTrialsFile = "trials.jsonl";

/// Writes the chart files of a study into DIR; returns their names.
using ChartWriter = std::function<std::vector<std::string>(const StudySpec&, const StudySummary&,
                                                           const std::filesystem::path& dir)>;

struct StudyOutputs {
  std::vector<std::string> files;  ///< written, names relative to DIR (the OMPL log as given)
  StudySummary summary;
};

/// Sorts `trials` into grid order (play levels, variants, runs as in spec.grid); trials
/// outside the grid go last in their given order.
void SortTrials(const StudySpec& spec, std::vector<StudyTrialRecord>& trials);

/// Writes summary.csv, summary.json, table.md (atomically), the charts (when `charts` is
/// set; a chart that fails is reported on `warnings` and skipped) and the OMPL log (when
/// ompl_log is not empty). Throws std::filesystem::filesystem_error when a file cannot be
/// written.
StudyOutputs WriteStudyOutputs(const StudySpec& spec, std::vector<StudyTrialRecord> trials,
                               const std::filesystem::path& dir, const ChartWriter& charts,
                               const std::string& ompl_log, double total_time_s, std::vector<std::string>* warnings);

/// study.json of DIR; throws InputError when missing or malformed.
StudySpec ReadStudySpec(const std::filesystem::path& dir);

/// The checks a journal's trial must pass against its study: its play level and variant
/// in the grid, run in range, belonging to the spec's shard, seed as TrialSeed gives it.
/// Returns the trial's grid index or throws InputError naming `file`.
std::size_t CheckTrial(const StudySpec& spec, const StudyTrialRecord& trial, const std::string& file, bool check_shard);

struct MergeResult {
  StudySpec spec;  ///< shard 1/1
  std::vector<StudyTrialRecord> trials;  ///< grid order, one per trial present in any input
  std::size_t missing = 0;          ///< grid trials no input has
  std::size_t duplicates = 0;       ///< trials found in more than one input (identical but for timing)
};

/// Merges study folders made with the same arguments but --shard (checked: a difference is
/// an InputError naming the folder and the option). A trial found twice must agree but for
/// its timing keys (else InputError). Writes out_dir/study.json, out_dir/trials.jsonl (grid
/// order) and the outputs of WriteStudyOutputs.
MergeResult MergeStudyDirs(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir,
                           const ChartWriter& charts, const std::string& ompl_log,
                           std::vector<std::string>* warnings);

/// Local time now as ISO 8601 in UTC ("2026-12-13T05:45:32Z").
std::string UtcNow();
/// gethostname(), or "UNKNOWN".
std::string HostName();

}  // namespace nudge

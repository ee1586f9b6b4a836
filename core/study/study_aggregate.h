#pragma once
// The statistics of a study per cell (play level, variant), from its trials:
// success rate, time (mean, median, standard deviation with n - 1, quartiles, min, max:
// over all trials, unsolved ones counted at the time they stopped, as the paper's
// Table I and `nudge-bench plan`), iterations, collision checks, and per active part the
// used displacement and the penetration-depth bracket (over the solved trials).
// Quartiles: linear interpolation between order statistics (type 7 of Hyndman and Fan,
// numpy's default).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/study/study_spec.h"
#include "core/study/study_trial_record.h"

namespace nudge {

struct SampleStats {
  std::size_t n = 0;
  double mean = 0, median = 0, stddev = 0, min = 0, max = 0, q25 = 0, q75 = 0;
};
/// Stats of the values (all zeros for none; stddev 0 for one).
SampleStats DescribeSamples(std::vector<double> values);

struct CellPartStats {
  std::string name;
  SampleStats used_displacement;  ///< solved trials
  SampleStats pd_lower;           ///< solved trials with a bracket
  SampleStats pd_upper;
};

struct CellStats {
  double play = 0.0;
  std::string variant;
  std::size_t expected = 0;  ///< runs in the grid (all shards)
  std::size_t trials = 0;    ///< present
  std::size_t solved = 0;
  double success_rate = 0.0;  ///< solved / trials (0 without trials)
  SampleStats time_s;         ///< search time, all trials
  SampleStats time_solved_s;  ///< search time, solved trials
  SampleStats total_s;        ///< whole trial, all trials
  SampleStats iterations;
  SampleStats collision_checks;
  std::vector<std::pair<std::string, std::size_t>> statuses;  ///< status -> count, sorted
  std::vector<CellPartStats> parts;  ///< spec.parts order
  /// Largest over the parts, per solved trial: what the charts draw.
  SampleStats max_used_displacement;
  SampleStats max_pd_upper;
  SampleStats max_pd_lower;
};

struct StudySummary {
  std::vector<CellStats> cells;  ///< grid order: plays, then variants
  std::size_t expected_trials = 0;  ///< the whole grid
  std::size_t trials = 0;
  double trials_s = 0.0;  ///< sum of total_s
  const CellStats& Cell(std::size_t play_index, std::size_t variant_index, std::size_t variant_count) const {
    return cells[play_index * variant_count + variant_index];
  }
};

/// Trials whose (play, variant) is not in the spec's grid are ignored.
StudySummary SummariseStudy(const StudySpec& spec, const std::vector<StudyTrialRecord>& trials);

}  // namespace nudge

#pragma once
// The summaries of a study (core/study/study_aggregate.h) as text:
//   summary.csv   one row per cell (play level, variant), columns below, RFC 4180 quoting
//   summary.json  {"study": study.json's content, "expected_trials", "trials",
//                  "cells": [{play, variant, expected, trials, solved, success_rate,
//                  statuses, time_s, time_solved_s, total_s, iterations, collision_checks:
//                  {n, mean, median, stddev, min, max, q25, q75}, max_used_displacement,
//                  max_pd_lower, max_pd_upper, parts: [{name, used_displacement, pd_lower,
//                  pd_upper}]}]}
//   table.md      the paper's Table I: one row per play level, one column per variant,
//                 each cell "solved/trials: mean / median / std. dev." of the search time
//                 in seconds, then a second table of the used displacement and the
//                 penetration depth bracket.

#include <string>

#include "core/study/study_aggregate.h"
#include "core/study/study_spec.h"

namespace nudge {

/// Columns: scene, play, variant, expected, trials, solved, success_rate, time_mean_s,
/// time_median_s, time_stddev_s, time_min_s, time_max_s, time_q25_s, time_q75_s,
/// iterations_mean, iterations_median, collision_checks_mean, collision_checks_median,
/// used_displacement_max_mean, pd_upper_max_mean, pd_lower_max_mean, then per active part
/// P: P_used_mean, P_used_max, P_pd_lower_mean, P_pd_upper_mean, P_pd_upper_max. Empty
/// fields where a cell has no (solved) trials.
std::string SummaryCsv(const StudySpec& spec, const StudySummary& summary);
std::string SummaryJson(const StudySpec& spec, const StudySummary& summary);
std::string TableMarkdown(const StudySpec& spec, const StudySummary& summary);

}  // namespace nudge

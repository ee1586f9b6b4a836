#pragma once
// The charts of a study (render/chart.h), written as PNG into the study folder:
//   time_vs_play.png      per variant the median search time against the play level, with
//                         the quartiles as dashed lines (the spread)
//   success_vs_play.png   per variant the success rate against the play level
//   depth_vs_play.png     per variant the mean, over the solved trials, of the largest
//                         used displacement (solid) and of the largest penetration-depth
//                         upper bound (dashed), with the play itself (grey, dashed): the
//                         planner's bound used <= play against the exact depth
// Play levels in increasing order on x; cells without (solved) trials are left out.

#include <filesystem>
#include <string>
#include <vector>

#include "core/study/study_aggregate.h"
#include "core/study/study_spec.h"

namespace nudge::cli {

/// Writes the three charts; returns their file names. Throws what render/ throws.
std::vector<std::string> WriteStudyCharts(const StudySpec& spec, const StudySummary& summary,
                                          const std::filesystem::path& dir);

}  // namespace nudge::cli

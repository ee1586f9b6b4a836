#pragma once
// The progress line of a running `nudge min-play` on a terminal (tools/nudge/progress_line.h
// draws it on stderr, rewritten in place; nothing at all when stderr is not a terminal),
// e.g.
//   min-play 12.3 s: pin-3, planning play 0.512 mm, trial 2/3, best so far 0.55 mm (largest failed 0.48 mm)
// The search that runs (the common play scale or a part), what it does (planning a level,
// the local optimisation of a path, the necessity test with the part fixed), the level,
// the trial, and the search's bracket so far.

#include <string>

#include "core/solve/min_play_search.h"

namespace nudge::cli {

/// The line's text for `progress` (no control characters); `units` labels the parts'
/// plays ("mm"; the common search's level is a factor without units).
std::string FormatMinPlayProgress(const MinPlayProgress& progress, const std::string& units);

}  // namespace nudge::cli

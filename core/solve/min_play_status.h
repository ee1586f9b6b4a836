#pragma once
// How a `nudge min-play` run ended, typed (STYLE.md habit 18: statuses as enums, turned
// into text only at the edge): report.json's "status" and the page say it in the same
// word.

#include "core/solve/min_play_search.h"

namespace nudge {

enum class MinPlayStatus {
  kComplete,     ///< every part's search ran to its end
  kTimeLimit,    ///< the total time limit ended it: what was found until then
  kInterrupted,  ///< Ctrl-C or SIGTERM: what was found until then
};

/// kInterrupted before kTimeLimit, else kComplete.
MinPlayStatus StatusOf(const MinPlayResult& result);

/// "complete" | "time_limit" | "interrupted" (report.json).
const char* ToString(MinPlayStatus status);

}  // namespace nudge

#include "core/solve/min_play_status.h"

namespace nudge {

MinPlayStatus StatusOf(const MinPlayResult& result) {
  if (result.interrupted) return MinPlayStatus::kInterrupted;
  if (result.out_of_time) return MinPlayStatus::kTimeLimit;
  return MinPlayStatus::kComplete;
}

const char* ToString(MinPlayStatus status) {
  switch (status) {
    case MinPlayStatus::kComplete: return "complete";
    case MinPlayStatus::kTimeLimit: return "time_limit";
    case MinPlayStatus::kInterrupted: return "interrupted";
  }
  return "complete";
}

}  // namespace nudge

#include "core/util/plan_status.h"

namespace nudge {

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
    case PlanStatus::kInterrupted: return "interrupted";
    case PlanStatus::kNodeLimit: return "node_limit";
    case PlanStatus::kUnverified: return "unverified";
  }
  return "unknown";
}

std::optional<PlanStatus> PlanStatusFromString(const std::string& text) {
  for (const PlanStatus s : {PlanStatus::kSolved, PlanStatus::kTimeout, PlanStatus::kInvalidStart,
                             PlanStatus::kInvalidGoal, PlanStatus::kInterrupted, PlanStatus::kNodeLimit,
                             PlanStatus::kUnverified})
    if (ToString(s) == text) return s;
  return std::nullopt;
}

}  // namespace nudge

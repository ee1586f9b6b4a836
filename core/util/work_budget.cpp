#include "core/util/work_budget.h"

#include <algorithm>
#include <cmath>

namespace nudge {

WorkBudget::WorkBudget(const StopSignal& stop, std::optional<std::uint64_t> max_motion_checks)
    : stop_(stop), max_motion_checks_(max_motion_checks) {}

void WorkBudget::SetReserve(double seconds) {
  reserve_s_ = std::isfinite(seconds) ? std::max(0.0, seconds) : 0.0;
}

bool WorkBudget::Interrupted() const { return stop_.Interrupted(); }

bool WorkBudget::Exhausted(std::uint64_t running) const {
  if (Interrupted()) return true;
  if (max_motion_checks_ && charged_ + running >= *max_motion_checks_) {
    ended_early_ = true;
    return true;
  }
  if (const auto deadline = stop_.Deadline()) {
    const auto reserve = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(reserve_s_));
    if (Clock::now() + reserve >= *deadline) {
      ended_early_ = true;
      return true;
    }
  }
  return false;
}

}  // namespace nudge

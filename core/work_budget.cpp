#include "core/work_budget.h"

#include <algorithm>
#include <cmath>

namespace nudge {

WorkBudget::WorkBudget(const std::atomic<bool>* interrupt, std::optional<Clock::time_point> deadline,
                       std::optional<std::uint64_t> max_motion_checks)
    : interrupt_(interrupt), deadline_(deadline), max_motion_checks_(max_motion_checks) {}

void WorkBudget::SetReserve(double seconds) {
  reserve_s_ = std::isfinite(seconds) ? std::max(0.0, seconds) : 0.0;
}

bool WorkBudget::Interrupted() const {
  return interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed);
}

bool WorkBudget::Exhausted(std::uint64_t running) const {
  if (Interrupted()) return true;
  if (max_motion_checks_ && charged_ + running >= *max_motion_checks_) {
    cut_short_ = true;
    return true;
  }
  if (deadline_) {
    const auto reserve = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(reserve_s_));
    if (Clock::now() + reserve >= *deadline_) {
      cut_short_ = true;
      return true;
    }
  }
  return false;
}

}  // namespace nudge

#include "core/stop_condition.h"

#include <cmath>

namespace nudge {

StopCondition::StopCondition(double time_limit_s, std::optional<std::uint64_t> max_iterations,
                             std::optional<std::uint64_t> max_nodes,
                             const std::atomic<bool>* interrupt)
    : start_(Clock::now()),
      max_iterations_(max_iterations),
      max_nodes_(max_nodes),
      interrupt_(interrupt) {
  if (time_limit_s > 0.0 && std::isfinite(time_limit_s))
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(time_limit_s));
}

std::optional<PlanStatus> StopCondition::Check(std::uint64_t iterations,
                                               std::uint64_t nodes) const {
  if (interrupt_ && interrupt_->load(std::memory_order_relaxed)) return PlanStatus::kInterrupted;
  if (max_iterations_ && iterations >= *max_iterations_) return PlanStatus::kTimeout;
  if (max_nodes_ && nodes >= *max_nodes_) return PlanStatus::kNodeLimit;
  if (deadline_ && Clock::now() >= *deadline_) return PlanStatus::kTimeout;
  return std::nullopt;
}

double StopCondition::ElapsedSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace nudge

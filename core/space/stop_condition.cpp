#include "core/space/stop_condition.h"

namespace nudge {

StopCondition::StopCondition(double time_limit_s, std::optional<std::uint64_t> max_iterations,
                             std::optional<std::uint64_t> max_nodes)
    : start_(Clock::now()),
      signal_(StopSignal::After(time_limit_s, nullptr, start_)),
      max_iterations_(max_iterations),
      max_nodes_(max_nodes) {}

StopCondition::StopCondition(const StopSignal& signal, std::optional<std::uint64_t> max_iterations,
                             std::optional<std::uint64_t> max_nodes)
    : start_(Clock::now()), signal_(signal), max_iterations_(max_iterations), max_nodes_(max_nodes) {}

std::optional<PlanStatus> StopCondition::Check(std::uint64_t iterations,
                                               std::uint64_t nodes) const {
  if (signal_.Interrupted()) return PlanStatus::kInterrupted;
  if (max_iterations_ && iterations >= *max_iterations_) return PlanStatus::kTimeout;
  if (max_nodes_ && nodes >= *max_nodes_) return PlanStatus::kNodeLimit;
  if (signal_.DeadlinePassed()) return PlanStatus::kTimeout;
  return std::nullopt;
}

StopCondition StopCondition::WithCancel(const std::atomic<bool>* cancel) const {
  StopCondition out = *this;
  out.signal_ = signal_.WithCancel(cancel);
  return out;
}

double StopCondition::ElapsedSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace nudge

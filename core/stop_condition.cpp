#include "core/stop_condition.h"

#include <cmath>

namespace nudge {
namespace {

std::optional<StopSignal::Clock::time_point> DeadlineAfter(StopSignal::Clock::time_point from, double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds)) return std::nullopt;
  return from + std::chrono::duration_cast<StopSignal::Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

StopSignal StopSignal::After(double time_limit_s, const std::atomic<bool>* interrupt, Clock::time_point from) {
  return StopSignal(interrupt, DeadlineAfter(from, time_limit_s));
}

StopSignal StopSignal::Within(double seconds) const {
  StopSignal out = *this;
  const auto own = DeadlineAfter(Clock::now(), seconds);
  if (own && (!deadline_ || *own < *deadline_)) out.deadline_ = own;
  return out;
}

StopSignal StopSignal::WithCancel(const std::atomic<bool>* cancel) const {
  StopSignal out = *this;
  out.cancel_ = cancel;
  return out;
}

std::optional<PlanStatus> StopSignal::Reached() const {
  if (Interrupted()) return PlanStatus::kInterrupted;
  if (DeadlinePassed()) return PlanStatus::kTimeout;
  return std::nullopt;
}

void StopSignal::ThrowIfStopped() const {
  if (const auto status = Reached()) throw StopRequested(*status);
}

StopRequested::StopRequested(PlanStatus status)
    : std::runtime_error(status == PlanStatus::kInterrupted ? "interrupted" : "the time limit ran out"),
      status_(status) {}

StopCondition::StopCondition(double time_limit_s, std::optional<std::uint64_t> max_iterations,
                             std::optional<std::uint64_t> max_nodes,
                             const std::atomic<bool>* interrupt)
    : start_(Clock::now()),
      signal_(interrupt, DeadlineAfter(start_, time_limit_s)),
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

double StopCondition::ElapsedSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace nudge

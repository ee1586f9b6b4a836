#include "core/util/stop_signal.h"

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

StopSignal StopSignal::WithoutDeadline() const {
  StopSignal out = *this;
  out.deadline_.reset();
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

}  // namespace nudge

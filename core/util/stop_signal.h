#pragma once
// StopSignal: what ends every long loop of a command, as one plain value copied into each
// part that polls it (the collision checker's motion checks, the scene loading, the tree
// building, the planners, the post-processing and the analyses): the command's deadline,
// counted from the command's start (--time-limit covers all of its work), and the
// interrupt flag a signal handler sets (tools/nudge/interrupt.h). Polling it costs an
// atomic load and a clock reading. It is the one stop value passed down, as OMPL passes one
// termination condition to both solve and simplify: the raw interrupt flag enters here
// and nowhere else. Two wrappers add counts to it and still poll it: the planners'
// StopCondition (core/space/stop_condition.h: iteration and node limits) and the
// post-processing's WorkBudget (core/util/work_budget.h: a motion-check budget and a time
// reserve).
//
// StopRequested: thrown by the steps that have no partial answer to return (loading a
// scene, building the collision structures) when their signal is reached; the command
// catches it and writes its report with the status it carries.

#include <atomic>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "core/util/plan_status.h"

namespace nudge {

class StopSignal {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops.
  StopSignal() = default;
  /// interrupt may be null; nullopt: no deadline.
  StopSignal(const std::atomic<bool>* interrupt, std::optional<Clock::time_point> deadline)
      : interrupt_(interrupt), deadline_(deadline) {}
  /// A deadline time_limit_s after `from` (<= 0 or infinite: none).
  static StopSignal After(double time_limit_s, const std::atomic<bool>* interrupt = nullptr,
                          Clock::time_point from = Clock::now());

  /// This signal with its deadline moved earlier to now + seconds when that comes first
  /// (seconds <= 0 or infinite: unchanged): one trial's own limit within the run's.
  StopSignal Within(double seconds) const;
  /// This signal also stopped, as by the interrupt, by `cancel` (may be null): a planner
  /// thread whose search another thread has already won (core/plan/planner.cpp).
  StopSignal WithCancel(const std::atomic<bool>* cancel) const;
  /// This signal without its deadline (the interrupt and cancel flags kept): for a step
  /// that ends only when stopped from outside (the minimal-play search's local
  /// optimisation, whose motion checks the checker's own stop still ends at the deadline).
  StopSignal WithoutDeadline() const;

  bool Interrupted() const {
    return (interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed)) ||
           (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed));
  }
  bool DeadlinePassed() const { return deadline_ && Clock::now() >= *deadline_; }
  /// kInterrupted (the interrupt or the cancel flag), kTimeout (the deadline passed), or
  /// nullopt to go on.
  std::optional<PlanStatus> Reached() const;
  bool Stopped() const { return Interrupted() || DeadlinePassed(); }
  /// Throws StopRequested when Reached().
  void ThrowIfStopped() const;

  std::optional<Clock::time_point> Deadline() const { return deadline_; }

 private:
  const std::atomic<bool>* interrupt_ = nullptr;
  const std::atomic<bool>* cancel_ = nullptr;
  std::optional<Clock::time_point> deadline_;
};

/// A step ended by its StopSignal before it had anything to return.
class StopRequested : public std::runtime_error {
 public:
  explicit StopRequested(PlanStatus status);
  /// kInterrupted or kTimeout.
  PlanStatus Status() const { return status_; }

 private:
  PlanStatus status_;
};

}  // namespace nudge

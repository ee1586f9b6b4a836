#pragma once
// When work must stop.
//
// StopSignal: what ends every long loop of a command, as one plain value copied into each
// part that polls it (the collision checker's motion checks, the scene loading, the tree
// building, the planners, the post-processing and the analyses): the command's deadline,
// counted from the command's start (--time-limit covers all of its work), and the
// interrupt flag a signal handler sets (tools/nudge/interrupt.h). Polling it costs an
// atomic load and a clock reading.
//
// StopCondition: when a planner must stop (ompl's PlannerTerminationCondition, as a plain
// value): a StopSignal plus an iteration limit and a node limit. Tests stop planners by
// iterations with a fixed seed, never by time.
//
// StopRequested: thrown by the steps that have no partial answer to return (loading a
// scene, building the collision structures) when their signal is reached; the command
// catches it and writes its report with the status it carries.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "core/plan_result.h"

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
  /// thread whose search another thread has already won (core/planner.cpp).
  StopSignal WithCancel(const std::atomic<bool>* cancel) const;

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
  const std::atomic<bool>* Interrupt() const { return interrupt_; }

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

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// time_limit_s <= 0 or infinite: no time limit. interrupt may be null.
  StopCondition(double time_limit_s, std::optional<std::uint64_t> max_iterations,
                std::optional<std::uint64_t> max_nodes = std::nullopt,
                const std::atomic<bool>* interrupt = nullptr);
  /// Stops at `signal` (its deadline is the time limit) or at the counts.
  StopCondition(const StopSignal& signal, std::optional<std::uint64_t> max_iterations,
                std::optional<std::uint64_t> max_nodes = std::nullopt);

  /// The status to stop with, or nullopt to go on.
  std::optional<PlanStatus> Check(std::uint64_t iterations, std::uint64_t nodes) const;
  /// Seconds since this condition was made (the search's time).
  double ElapsedSeconds() const;
  /// When the time limit runs out (nullopt: no time limit); the post-processing of the
  /// run's path ends by it too (core/path_postprocess.h, PostProcessOptions::deadline).
  std::optional<Clock::time_point> Deadline() const { return signal_.Deadline(); }
  const std::atomic<bool>* Interrupt() const { return signal_.Interrupt(); }
  /// The deadline and the interrupt, without the counts: what the motion checks poll.
  const StopSignal& Signal() const { return signal_; }

 private:
  Clock::time_point start_;
  StopSignal signal_;
  std::optional<std::uint64_t> max_iterations_;
  std::optional<std::uint64_t> max_nodes_;
};

}  // namespace nudge

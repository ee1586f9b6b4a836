#pragma once
// When a planner must stop: StopCondition (ompl's PlannerTerminationCondition, as a plain
// value) is the run's StopSignal (core/util/stop_signal.h: the command's deadline and
// interrupt, the one stop value every long step polls) plus an iteration limit and a node
// limit, and, for one thread of a multi-threaded search, the cancel flag of the search
// another thread won (WithCancel). Tests stop planners by iterations with a fixed seed,
// never by time. StopRequested (core/util/stop_signal.h) is thrown by the steps that have
// no partial answer.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "core/util/plan_status.h"
#include "core/util/stop_signal.h"

namespace nudge {

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// time_limit_s <= 0 or infinite: no time limit; nothing else stops it (benchmarks,
  /// tests). A run that can be interrupted passes its StopSignal (the next constructor).
  StopCondition(double time_limit_s, std::optional<std::uint64_t> max_iterations,
                std::optional<std::uint64_t> max_nodes = std::nullopt);
  /// Stops at `signal` (its deadline is the time limit) or at the counts.
  StopCondition(const StopSignal& signal, std::optional<std::uint64_t> max_iterations,
                std::optional<std::uint64_t> max_nodes = std::nullopt);

  /// The status to stop with, or nullopt to go on.
  std::optional<PlanStatus> Check(std::uint64_t iterations, std::uint64_t nodes) const;
  /// Seconds since this condition was made (the search's time).
  double ElapsedSeconds() const;
  /// The deadline and the interrupt, without the counts: what the motion checks poll, and
  /// what the post-processing of the run's path ends by (PostProcessOptions::stop).
  const StopSignal& Signal() const { return signal_; }
  /// Signal().Deadline(): when the time limit runs out (nullopt: no time limit).
  std::optional<Clock::time_point> Deadline() const { return signal_.Deadline(); }
  /// This condition also stopped, as by the interrupt, by `cancel` (may be null): a planner
  /// thread whose search another thread has already won (core/plan/planner.cpp).
  StopCondition WithCancel(const std::atomic<bool>* cancel) const;

 private:
  Clock::time_point start_;
  StopSignal signal_;
  std::optional<std::uint64_t> max_iterations_;
  std::optional<std::uint64_t> max_nodes_;
};

}  // namespace nudge

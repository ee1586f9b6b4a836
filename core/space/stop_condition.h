#pragma once
// When work must stop.
//
// StopSignal (core/util/stop_signal.h): what ends every long loop of a command, as one plain value copied into each
// part that polls it (the collision checker's motion checks, the scene loading, the tree
// building, the planners, the post-processing and the analyses): the command's deadline,
// counted from the command's start (--time-limit covers all of its work), and the
// interrupt flag a signal handler sets (tools/nudge/interrupt.h). Polling it costs an
// atomic load and a clock reading.
//
// StopCondition: when a planner must stop (ompl's PlannerTerminationCondition, as a plain
// value): a StopSignal plus an iteration limit and a node limit. Tests stop planners by
// iterations with a fixed seed, never by time.
// StopRequested (core/util/stop_signal.h) is thrown by the steps that have no partial answer.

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
  /// run's path ends by it too (core/path/path_postprocess.h, PostProcessOptions::deadline).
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

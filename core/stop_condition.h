#pragma once
// When a planner must stop (ompl's PlannerTerminationCondition, as a plain value): a time
// limit, an iteration limit, a node limit and an external interrupt flag (set by a signal
// handler). Tests stop planners by iterations with a fixed seed, never by time.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

#include "core/plan_result.h"

namespace nudge {

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// time_limit_s <= 0 or infinite: no time limit. interrupt may be null.
  StopCondition(double time_limit_s, std::optional<std::uint64_t> max_iterations,
                std::optional<std::uint64_t> max_nodes = std::nullopt,
                const std::atomic<bool>* interrupt = nullptr);

  /// The status to stop with, or nullopt to go on.
  std::optional<PlanStatus> Check(std::uint64_t iterations, std::uint64_t nodes) const;
  double ElapsedSeconds() const;
  /// When the time limit runs out (nullopt: no time limit); the post-processing of the
  /// run's path ends by it too (core/path_postprocess.h, PostProcessOptions::deadline).
  std::optional<Clock::time_point> Deadline() const { return deadline_; }
  const std::atomic<bool>* Interrupt() const { return interrupt_; }

 private:
  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
  std::optional<std::uint64_t> max_iterations_;
  std::optional<std::uint64_t> max_nodes_;
  const std::atomic<bool>* interrupt_;
};

}  // namespace nudge

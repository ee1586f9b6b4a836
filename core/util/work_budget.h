#pragma once
// How much work the post-processing of a path may still do (core/path/path_postprocess.h):
// the run's StopSignal (core/util/stop_signal.h: the deadline and the interrupt flag, as
// StopCondition holds it for the search) plus a budget of motion checks (deterministic:
// what tests and reproducible limits use). The steps that only improve a valid path (shortcutting, displacement
// minimisation) ask Exhausted() before each attempt and stop early, leaving the path valid;
// the final verification and repair do not ask (a path is reported only once verified).
//
// Time: Exhausted() answers true once less than `reserve` seconds are left before the
// deadline: the reserve is what the steps that always run are expected to take
// (PostProcessPath sets it from the time the first verification took).

#include <chrono>
#include <cstdint>
#include <optional>

#include "core/util/stop_signal.h"

namespace nudge {

class WorkBudget {
 public:
  using Clock = std::chrono::steady_clock;

  /// By default no limit at all (nullopt: no check budget).
  explicit WorkBudget(const StopSignal& stop = {}, std::optional<std::uint64_t> max_motion_checks = std::nullopt);

  /// Seconds kept free before the deadline (>= 0).
  void SetReserve(double seconds);
  /// Adds motion checks spent by a finished step.
  void Charge(std::uint64_t motion_checks) { charged_ += motion_checks; }

  bool Interrupted() const;
  /// Interrupted, or less than the reserve left before the deadline, or the checks charged
  /// plus `running` (those of the step asking) reached max_motion_checks.
  bool Exhausted(std::uint64_t running = 0) const;
  /// Whether Exhausted() said so because of the deadline or the check budget (not the
  /// interrupt), at least once: the steps asking ended early with a valid path.
  bool EndedEarly() const { return ended_early_; }

 private:
  StopSignal stop_;
  std::optional<std::uint64_t> max_motion_checks_;
  double reserve_s_ = 0.0;
  std::uint64_t charged_ = 0;
  mutable bool ended_early_ = false;
};

}  // namespace nudge

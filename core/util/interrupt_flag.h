#pragma once
// The interrupt flag that long steps poll between units of work (the planners, the
// post-processing, the local optimiser): a pointer to an atomic bool that a signal handler
// or another thread sets (tools/nudge's Ctrl-C and SIGTERM handling), null when nothing
// can interrupt the step.

#include <atomic>

namespace nudge {

/// Whether `flag` (may be null) is set. Relaxed: the flag carries no data with it; a step
/// sees it at its next poll.
inline bool Interrupted(const std::atomic<bool>* flag) {
  return flag != nullptr && flag->load(std::memory_order_relaxed);
}

}  // namespace nudge

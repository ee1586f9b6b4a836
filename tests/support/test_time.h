#pragma once
// Wall-clock allowances of the tests that check a command or a step ends at its deadline.

#include <cstdlib>

namespace nudge::test {

/// Wall-clock allowances of the limit and signal tests are multiplied by this
/// (NUDGE_TEST_TIME_FACTOR, at least 1; tools/sanitize sets 3 for its slower build).
inline double TestTimeFactor() {
  const char* f = std::getenv("NUDGE_TEST_TIME_FACTOR");
  const double v = f ? std::atof(f) : 1.0;
  return v >= 1.0 ? v : 1.0;
}

/// How much a loaded machine stretched a run's wall clock: wall / CPU seconds, at least 1 and
/// at most 4 (a process that sleeps past its deadline, waiting on something, must still
/// fail). The work a run does after its deadline, until its next poll of the stop, is CPU
/// work; on a machine whose other jobs leave it a third of a core it takes three times as
/// long in wall-clock time, and an allowance for it is stretched by this.
inline double LoadStretch(double cpu_seconds, double wall_seconds) {
  if (!(cpu_seconds > 0.0) || !(wall_seconds > 0.0)) return 1.0;
  const double stretch = wall_seconds / cpu_seconds;
  return stretch < 1.0 ? 1.0 : stretch > 4.0 ? 4.0 : stretch;
}

}  // namespace nudge::test

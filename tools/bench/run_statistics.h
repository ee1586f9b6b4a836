#pragma once
// Statistics of repeated timed runs for the benchmarks (pure functions, header-only so the
// tests can use them without linking nudge-bench).
//
// A run either solved (its time is exact) or stopped at the time limit (its time is
// censored: the true time to solve is at least the time it stopped at). As the paper's
// Table I, mean, median and standard deviation (n - 1) are taken over all runs with each
// unsolved run counted at the time it stopped. Censored times are the largest ones (every
// run has the same limit), so the median is exact only when none of the runs it is taken
// from is censored; otherwise it is a lower bound on the median time to solve:
//   sorted times t_0 <= ... <= t_{n-1}, the median uses index n/2 (and n/2 - 1 for even n),
//   the last `censored` indices are the unsolved runs, so the median is a lower bound
//   exactly when censored >= n - n/2 (= ceil(n / 2)).
// The mean is a lower bound as soon as one run is censored.
//
// Ratios against a baseline (baseline median / variant median, "how many times faster"):
// exact when both medians are exact; a lower bound when only the baseline's median is
// censored (the baseline is at least that slow); an upper bound when only the variant's
// is; unknown when both are.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstddef>
#include <string>
#include <vector>

namespace nudge::bench {

struct RunTime {
  double time_s = 0.0;
  bool solved = false;
};

struct RunStats {
  std::size_t runs = 0;
  std::size_t solved = 0;
  double success_rate = 0.0;   ///< solved / runs (0 with no runs)
  double mean_s = 0.0;
  double median_s = 0.0;
  double stddev_s = 0.0;       ///< sample standard deviation (n - 1); 0 with fewer than 2 runs
  bool mean_is_lower_bound = false;    ///< some run was censored
  bool median_is_lower_bound = false;  ///< the median comes from a censored run
};

/// CPU time of the whole process so far, s (every thread; CLOCK_PROCESS_CPUTIME_ID). On a
/// loaded machine the wall-clock time of a run overstates its work; the CPU time a run
/// consumed (the difference of two readings) does not.
inline double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Median of values (the mean of the two middle ones for an even count); 0 when empty.
inline double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

inline RunStats Summarise(const std::vector<RunTime>& runs) {
  RunStats s;
  s.runs = runs.size();
  if (runs.empty()) return s;
  std::vector<double> t;
  t.reserve(runs.size());
  for (const RunTime& r : runs) {
    t.push_back(r.time_s);
    if (r.solved) ++s.solved;
  }
  const double n = static_cast<double>(runs.size());
  const std::size_t censored = runs.size() - s.solved;
  s.success_rate = static_cast<double>(s.solved) / n;
  for (const double x : t) s.mean_s += x / n;
  s.median_s = Median(t);
  if (runs.size() > 1) {
    double ss = 0.0;
    for (const double x : t) ss += (x - s.mean_s) * (x - s.mean_s);
    s.stddev_s = std::sqrt(ss / (n - 1.0));
  }
  s.mean_is_lower_bound = censored > 0;
  s.median_is_lower_bound = censored >= runs.size() - runs.size() / 2;
  return s;
}

enum class RatioKind { kExact, kLowerBound, kUpperBound, kUnknown };

struct Ratio {
  double value = 0.0;  ///< baseline median / variant median (0 when a median is 0)
  RatioKind kind = RatioKind::kExact;
};

/// How many times faster `variant` is than `baseline` in median, with what it means when
/// medians are censored (see the header comment).
inline Ratio MedianRatio(const RunStats& baseline, const RunStats& variant) {
  Ratio r;
  r.value = variant.median_s > 0.0 ? baseline.median_s / variant.median_s : 0.0;
  if (baseline.median_is_lower_bound && variant.median_is_lower_bound)
    r.kind = RatioKind::kUnknown;
  else if (baseline.median_is_lower_bound)
    r.kind = RatioKind::kLowerBound;
  else if (variant.median_is_lower_bound)
    r.kind = RatioKind::kUpperBound;
  return r;
}

/// `v` with `digits` decimals ("12.345"), after ">= " when it is a lower bound.
inline std::string FixedText(double v, int digits, bool lower_bound = false) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s%.*f", lower_bound ? ">= " : "", digits, v);
  return buffer;
}

/// "12.3", ">= 12.3", "<= 12.3" or "n/a" (both censored), with `digits` decimals.
inline std::string RatioText(const Ratio& r, int digits = 1) {
  if (r.kind == RatioKind::kUnknown || r.value <= 0.0) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, r.value);
  switch (r.kind) {
    case RatioKind::kLowerBound: return std::string(">= ") + buffer;
    case RatioKind::kUpperBound: return std::string("<= ") + buffer;
    default: return buffer;
  }
}

/// The JSON/report spelling of a RatioKind: "exact", "lower_bound", "upper_bound", "unknown".
inline std::string ToString(RatioKind kind) {
  switch (kind) {
    case RatioKind::kExact: return "exact";
    case RatioKind::kLowerBound: return "lower_bound";
    case RatioKind::kUpperBound: return "upper_bound";
    case RatioKind::kUnknown: return "unknown";
  }
  return "unknown";
}

/// Whether a ratio meets "at least `target`": exact or lower bound >= target. An upper
/// bound or unknown ratio does not show the target met.
inline bool MeetsAtLeast(const Ratio& r, double target) {
  return (r.kind == RatioKind::kExact || r.kind == RatioKind::kLowerBound) && r.value >= target;
}

/// Whether a growth ratio t(big) / t(small) meets "at most `target`": exact or upper bound
/// <= target (the upper bound arises when t(small) is censored, the lower when t(big) is).
inline bool MeetsAtMost(const Ratio& r, double target) {
  return (r.kind == RatioKind::kExact || r.kind == RatioKind::kUpperBound) && r.value <= target;
}

/// "PASS", or "FAIL" with the reason when the ratio could not show the target: "FAIL
/// (undecided: both medians at the time limit)" for an unknown ratio.
inline std::string Verdict(const Ratio& r, bool pass) {
  if (pass) return "PASS";
  if (r.kind == RatioKind::kUnknown) return "FAIL (undecided: both medians at the time limit)";
  return "FAIL";
}

}  // namespace nudge::bench

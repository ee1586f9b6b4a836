#pragma once
// The progress line of a running plan on a terminal: one line on stderr, rewritten in
// place ("\r" + text + erase to end of line), e.g.
//   searching: 12345 iterations, 678 nodes, 3.2 s, 12.5 mm to the goal
// Disabled (writes nothing at all) when stderr is not a terminal, so logs and pipes stay
// clean. Thread-safe: Update may be called from the planner's threads.

#include <mutex>
#include <string>

#include "core/plan/planner.h"

namespace nudge::cli {

class ProgressLine {
 public:
  /// enabled: whether to draw at all (usually isatty(STDERR_FILENO)).
  ProgressLine(bool enabled, std::string units);
  ~ProgressLine();

  /// Redraws the line with the search's progress.
  void Update(const PlanProgress& progress);
  /// Redraws the line with a free-form status ("post-processing the path").
  void Show(const std::string& text);
  /// Erases the line (before regular output).
  void Clear();
  bool Enabled() const { return enabled_; }

 private:
  void Draw(const std::string& text);

  bool enabled_;
  std::string units_;
  bool drawn_ = false;
  std::mutex mutex_;
};

/// The text of the line for a progress report (no control characters).
std::string FormatProgress(const PlanProgress& progress, const std::string& units);

}  // namespace nudge::cli

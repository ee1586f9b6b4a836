#include "tools/nudge/progress_line.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "tools/nudge/text_format.h"

namespace nudge::cli {

std::string FormatProgress(const PlanProgress& p, const std::string& units) {
  char elapsed[32];
  std::snprintf(elapsed, sizeof elapsed, "%.1f", p.elapsed_s);
  std::string text = "searching: " + std::to_string(p.iterations) + " iterations, " +
                     std::to_string(p.nodes) + " nodes, " + elapsed + " s";
  if (std::isfinite(p.distance_to_goal))
    text += ", " + FormatNumber(p.distance_to_goal) + " " + units + " to the goal";
  return text;
}

ProgressLine::ProgressLine(bool enabled, std::string units)
    : enabled_(enabled), units_(std::move(units)) {}

ProgressLine::~ProgressLine() { Clear(); }

void ProgressLine::Draw(const std::string& text) {
  std::fprintf(stderr, "\r%s\033[K", text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::Update(const PlanProgress& progress) {
  if (!enabled_) return;
  const std::string text = FormatProgress(progress, units_);
  std::lock_guard lock(mutex_);
  Draw(text);
}

void ProgressLine::Show(const std::string& text) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  Draw(text);
}

void ProgressLine::Clear() {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace nudge::cli

#include "tools/nudge/min_play_progress.h"

#include <cstdio>

#include "core/util/number_format.h"

namespace nudge::cli {

std::string FormatMinPlayProgress(const MinPlayProgress& p, const std::string& units) {
  const bool common = p.search == "common";
  const auto value = [&](double v) { return FormatLength(v) + (common || units.empty() ? "" : " " + units); };
  char elapsed[32];
  std::snprintf(elapsed, sizeof elapsed, "%.1f", p.elapsed_s);
  std::string text = std::string("min-play ") + elapsed + " s: " + (common ? "common play scale" : p.search) + ", ";
  if (p.phase == "planning") {
    text += "planning " + std::string(common ? "scale " : "play ") + value(p.level) + ", trial " +
            std::to_string(p.trial) + "/" + std::to_string(p.trials);
  } else if (p.phase == "necessity test") {
    text += "necessity test (fixed), trial " + std::to_string(p.trial) + "/" + std::to_string(p.trials);
  } else {
    text += p.phase + " of a path at " + value(p.level);
  }
  text += ", best so far " + (p.best ? value(*p.best) : std::string("none"));
  if (p.largest_failed) text += " (largest failed " + value(*p.largest_failed) + ")";
  return text;
}

}  // namespace nudge::cli

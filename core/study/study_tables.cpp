#include "core/study/study_tables.h"
#include "core/util/number_format.h"

#include <cstdio>
#include <sstream>

namespace nudge {
namespace {

using nlohmann::json;

std::string Num(double v) { return FormatSignificant(v, 6); }

std::string Fixed(double v, int digits) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string Csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

json StatsJson(const SampleStats& s) {
  return {{"n", s.n},       {"mean", s.mean}, {"median", s.median}, {"stddev", s.stddev},
          {"min", s.min},   {"max", s.max},   {"q25", s.q25},       {"q75", s.q75}};
}

/// The statistic, or an empty field without samples.
std::string Field(const SampleStats& s, double value) { return s.n ? Num(value) : std::string(); }

}  // namespace

std::string SummaryCsv(const StudySpec& spec, const StudySummary& summary) {
  std::ostringstream out;
  out << "scene,play,variant,expected,trials,solved,success_rate,time_mean_s,time_median_s,time_stddev_s,"
         "time_min_s,time_max_s,time_q25_s,time_q75_s,iterations_mean,iterations_median,"
         "collision_checks_mean,collision_checks_median,used_displacement_max_mean,pd_upper_max_mean,"
         "pd_lower_max_mean";
  for (const StudyPart& p : spec.parts)
    for (const char* c : {"_used_mean", "_used_max", "_pd_lower_mean", "_pd_upper_mean", "_pd_upper_max"})
      out << "," << Csv(p.name + c);
  out << "\n";
  for (const CellStats& c : summary.cells) {
    const SampleStats& t = c.time_s;
    out << Csv(spec.scene_name) << "," << PlayLevelText(c.play) << "," << Csv(c.variant) << "," << c.expected << ","
        << c.trials << "," << c.solved << "," << (c.trials ? Num(c.success_rate) : "") << ","
        << Field(t, t.mean) << "," << Field(t, t.median) << "," << Field(t, t.stddev) << "," << Field(t, t.min)
        << "," << Field(t, t.max) << "," << Field(t, t.q25) << "," << Field(t, t.q75) << ","
        << Field(c.iterations, c.iterations.mean) << "," << Field(c.iterations, c.iterations.median) << ","
        << Field(c.collision_checks, c.collision_checks.mean) << ","
        << Field(c.collision_checks, c.collision_checks.median) << ","
        << Field(c.max_used_displacement, c.max_used_displacement.mean) << ","
        << Field(c.max_pd_upper, c.max_pd_upper.mean) << "," << Field(c.max_pd_lower, c.max_pd_lower.mean);
    for (const CellPartStats& p : c.parts)
      out << "," << Field(p.used_displacement, p.used_displacement.mean) << ","
          << Field(p.used_displacement, p.used_displacement.max) << "," << Field(p.pd_lower, p.pd_lower.mean)
          << "," << Field(p.pd_upper, p.pd_upper.mean) << "," << Field(p.pd_upper, p.pd_upper.max);
    out << "\n";
  }
  return out.str();
}

std::string SummaryJson(const StudySpec& spec, const StudySummary& summary) {
  json cells = json::array();
  for (const CellStats& c : summary.cells) {
    json statuses = json::object();
    for (const auto& [status, n] : c.statuses) statuses[status] = n;
    json parts = json::array();
    for (const CellPartStats& p : c.parts)
      parts.push_back({{"name", p.name},
                       {"used_displacement", StatsJson(p.used_displacement)},
                       {"pd_lower", StatsJson(p.pd_lower)},
                       {"pd_upper", StatsJson(p.pd_upper)}});
    cells.push_back({{"play", c.play},
                     {"variant", c.variant},
                     {"expected", c.expected},
                     {"trials", c.trials},
                     {"solved", c.solved},
                     {"success_rate", c.success_rate},
                     {"statuses", statuses},
                     {"time_s", StatsJson(c.time_s)},
                     {"time_solved_s", StatsJson(c.time_solved_s)},
                     {"total_s", StatsJson(c.total_s)},
                     {"iterations", StatsJson(c.iterations)},
                     {"collision_checks", StatsJson(c.collision_checks)},
                     {"max_used_displacement", StatsJson(c.max_used_displacement)},
                     {"max_pd_lower", StatsJson(c.max_pd_lower)},
                     {"max_pd_upper", StatsJson(c.max_pd_upper)},
                     {"parts", parts}});
  }
  json j;
  j["study"] = ToJson(spec);
  // "partial": an interrupted run or one shard's folder; resume or merge completes it.
  j["status"] = summary.trials >= summary.expected_trials ? "complete" : "partial";
  j["expected_trials"] = summary.expected_trials;
  j["trials"] = summary.trials;
  j["statistics"] =
      "time over all trials of a cell, unsolved ones at the time they stopped; stddev with n - 1; "
      "quartiles by linear interpolation; displacement and depth over the solved trials";
  j["cells"] = std::move(cells);
  return j.dump(2) + "\n";
}

std::string TableMarkdown(const StudySpec& spec, const StudySummary& summary) {
  const std::size_t V = spec.grid.variants.size();
  std::ostringstream out;
  out << "# Study: " << spec.scene_name << "\n\n";
  out << "TABLE I. PERFORMANCE RESULTS (" << summary.trials << " of " << summary.expected_trials
      << " trials). Each cell: solved/trials, then the mean / median / std. dev. of the search time in "
         "seconds over all trials (unsolved ones at the time they stopped).\n\n";
  out << "| Model | Play (" << spec.units << ") |";
  for (const std::string& v : spec.grid.variants) out << " " << v << " |";
  out << "\n|---|---:|";
  for (std::size_t i = 0; i < V; ++i) out << "---|";
  out << "\n";
  for (std::size_t p = 0; p < spec.grid.plays.size(); ++p) {
    out << "| " << spec.scene_name << " | " << PlayLevelText(spec.grid.plays[p]) << " |";
    for (std::size_t v = 0; v < V; ++v) {
      const CellStats& c = summary.Cell(p, v, V);
      if (c.trials == 0) {
        out << " - |";
        continue;
      }
      out << " " << c.solved << "/" << c.trials << ": " << Fixed(c.time_s.mean, 3) << " / "
          << Fixed(c.time_s.median, 3) << " / " << Fixed(c.time_s.stddev, 3) << " |";
    }
    out << "\n";
  }
  out << "\nDisplacement used and penetration depth (largest over the active parts, mean over the solved "
         "trials, "
      << spec.units << "): used displacement, then the depth bracket [lower, upper].\n\n";
  out << "| Play (" << spec.units << ") |";
  for (const std::string& v : spec.grid.variants) out << " " << v << " |";
  out << "\n|---:|";
  for (std::size_t i = 0; i < V; ++i) out << "---|";
  out << "\n";
  for (std::size_t p = 0; p < spec.grid.plays.size(); ++p) {
    out << "| " << PlayLevelText(spec.grid.plays[p]) << " |";
    for (std::size_t v = 0; v < V; ++v) {
      const CellStats& c = summary.Cell(p, v, V);
      if (c.solved == 0) {
        out << " - |";
        continue;
      }
      out << " " << Num(c.max_used_displacement.mean);
      if (c.max_pd_upper.n) out << " [" << Num(c.max_pd_lower.mean) << ", " << Num(c.max_pd_upper.mean) << "]";
      out << " |";
    }
    out << "\n";
  }
  out << "\nA play level sets every active part's play; the scene's own plays:";
  if (spec.parts.empty()) out << " (no active parts)";
  for (const StudyPart& part : spec.parts) out << " " << part.name << " " << PlayLevelText(part.play);
  out << " " << spec.units << ".\n";
  return out.str();
}

}  // namespace nudge

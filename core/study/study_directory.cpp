#include "core/study/study_directory.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

#include "core/util/atomic_file.h"
#include "core/util/input_error.h"
#include "core/study/study_journal.h"
#include "core/study/study_ompl_log.h"
#include "core/study/study_tables.h"

namespace nudge {

namespace fs = std::filesystem;

namespace {

std::optional<std::size_t> GridIndexOf(const StudySpec& spec, const StudyTrialRecord& t) {
  const auto p = std::find(spec.grid.plays.begin(), spec.grid.plays.end(), t.play);
  const auto v = std::find(spec.grid.variants.begin(), spec.grid.variants.end(), t.variant);
  if (p == spec.grid.plays.end() || v == spec.grid.variants.end() || t.run < 0 || t.run >= spec.grid.runs)
    return std::nullopt;
  return GridIndex(spec.grid, {static_cast<std::size_t>(p - spec.grid.plays.begin()),
                               static_cast<std::size_t>(v - spec.grid.variants.begin()), t.run});
}

}  // namespace

void SortTrials(const StudySpec& spec, std::vector<StudyTrialRecord>& trials) {
  const std::size_t none = TrialCount(spec.grid);
  std::stable_sort(trials.begin(), trials.end(), [&](const StudyTrialRecord& a, const StudyTrialRecord& b) {
    return GridIndexOf(spec, a).value_or(none) < GridIndexOf(spec, b).value_or(none);
  });
}

StudyOutputs WriteStudyOutputs(const StudySpec& spec, std::vector<StudyTrialRecord> trials, const fs::path& dir,
                               const ChartWriter& charts, const std::string& ompl_log, double total_time_s,
                               std::vector<std::string>* warnings) {
  SortTrials(spec, trials);
  StudyOutputs out;
  out.summary = SummariseStudy(spec, trials);
  WriteFileAtomically(dir / "summary.csv", SummaryCsv(spec, out.summary));
  WriteFileAtomically(dir / "summary.json", SummaryJson(spec, out.summary));
  WriteFileAtomically(dir / "table.md", TableMarkdown(spec, out.summary));
  out.files = {"summary.csv", "summary.json", "table.md"};
  if (charts) {
    try {
      for (std::string& f : charts(spec, out.summary, dir)) out.files.push_back(std::move(f));
    } catch (const std::exception& e) {
      if (warnings) warnings->push_back(std::string("charts not written: ") + e.what());
    }
  }
  if (!ompl_log.empty()) {
    OmplLogInfo info;
    info.host = HostName();
    info.date = UtcNow();
    info.total_time_s = total_time_s;
    const fs::path log(ompl_log);
    if (log.has_parent_path()) fs::create_directories(log.parent_path());
    WriteFileAtomically(log, OmplLogText(spec, trials, info));
    out.files.push_back(ompl_log);
  }
  return out;
}

StudySpec ReadStudySpec(const fs::path& dir) {
  const fs::path file = dir / kStudyFile;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), std::nullopt, "", "missing: not a study folder");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(file.string(), std::nullopt, "", std::string("not JSON: ") + e.what());
  }
  return StudySpecFromJson(j, file.string());
}

std::size_t CheckTrial(const StudySpec& spec, const StudyTrialRecord& t, const std::string& file, bool check_shard) {
  const auto index = GridIndexOf(spec, t);
  const std::string who = "trial play " + PlayLevelText(t.play) + " variant " + t.variant + " run " + std::to_string(t.run);
  if (!index) throw InputError(file, std::nullopt, "", who + " is not in the study's grid");
  if (check_shard && static_cast<int>(*index % static_cast<std::size_t>(spec.shard.count)) != spec.shard.index - 1)
    throw InputError(file, std::nullopt, "", who + " does not belong to shard " + ToString(spec.shard));
  if (t.seed != TrialSeed(spec.grid.seed, t.play, t.variant, t.run))
    throw InputError(file, std::nullopt, "", who + " has seed " + std::to_string(t.seed) + ", not the study's");
  return *index;
}

MergeResult MergeStudyDirs(const std::vector<fs::path>& dirs, const fs::path& out_dir, const ChartWriter& charts,
                           const std::string& ompl_log, std::vector<std::string>* warnings) {
  if (dirs.empty()) throw InputError("command line", std::nullopt, "DIR", "no study folders to merge");
  MergeResult out;
  std::vector<StudySpec> specs;
  for (const fs::path& d : dirs) specs.push_back(ReadStudySpec(d));
  for (std::size_t i = 1; i < specs.size(); ++i) {
    const std::vector<std::string> diff = SpecDifferences(specs[i], specs[0], true);
    if (!diff.empty())
      throw InputError((dirs[i] / kStudyFile).string(), std::nullopt, "",
                       "not the same study as " + (dirs[0] / kStudyFile).string() + ": " + diff.front() +
                           " (\"here\" is this folder)");
  }
  out.spec = specs[0];
  out.spec.shard = Shard{1, 1};
  out.spec.ompl_log = ompl_log;
  std::map<std::size_t, StudyTrialRecord> by_index;
  double total_s = 0.0;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const fs::path file = dirs[i] / kTrialsFile;
    const JournalContents journal = ReadTrialJournal(file, false);
    if (journal.dropped_partial_line && warnings)
      warnings->push_back(file.string() + ": a partial last line (an interrupted study) was ignored");
    for (const StudyTrialRecord& t : journal.trials) {
      const std::size_t index = CheckTrial(specs[i], t, file.string(), true);
      const auto [it, inserted] = by_index.emplace(index, t);
      if (inserted) {
        total_s += t.total_s;
        continue;
      }
      ++out.duplicates;
      if (WithoutTiming(it->second) != WithoutTiming(t))
        throw InputError(file.string(), std::nullopt, "",
                         "trial play " + PlayLevelText(t.play) + " variant " + t.variant + " run " +
                             std::to_string(t.run) + " differs from the same trial in another folder");
    }
  }
  for (auto& [index, t] : by_index) out.trials.push_back(std::move(t));
  out.missing = TrialCount(out.spec.grid) - out.trials.size();

  fs::create_directories(out_dir);
  WriteFileAtomically(out_dir / kStudyFile, ToJson(out.spec).dump(2) + "\n");
  std::string lines;
  for (const StudyTrialRecord& t : out.trials) lines += TrialLine(t);
  WriteFileAtomically(out_dir / kTrialsFile, lines);
  WriteStudyOutputs(out.spec, out.trials, out_dir, charts, ompl_log, total_s, warnings);
  return out;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char b[40];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

std::string HostName() {
  char b[256] = {};
  if (gethostname(b, sizeof b - 1) != 0 || b[0] == '\0') return "UNKNOWN";
  return b;
}

}  // namespace nudge

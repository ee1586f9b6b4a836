#include "core/study/study_session.h"

#include <chrono>
#include <cstdio>
#include <ostream>
#include <set>

#include "core/util/atomic_file.h"
#include "core/util/input_error.h"
#include "core/study/study_journal.h"

namespace nudge {

namespace fs = std::filesystem;

StudySessionResult RunStudy(const Scene& scene, const StudySpec& spec, const StudySessionOptions& options,
                            const StudyBackend& backend) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  StudySessionResult result;
  const fs::path& dir = options.dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("command line", std::nullopt, "-o", dir.string() + " exists and is not a folder");
  fs::create_directories(dir);

  if (fs::exists(dir / kStudyFile, ec)) {
    const StudySpec existing = ReadStudySpec(dir);
    const std::vector<std::string> diff = SpecDifferences(spec, existing, false);
    if (!diff.empty()) {
      std::string message = "holds a study with other arguments (rerun with the same ones to resume, or use "
                            "another -o folder):";
      for (const std::string& d : diff) message += "\n  " + d;
      throw InputError((dir / kStudyFile).string(), std::nullopt, "", message);
    }
  }
  WriteFileAtomically(dir / kStudyFile, ToJson(spec).dump(2) + "\n");

  const fs::path journal_file = dir / kTrialsFile;
  JournalContents journal = ReadTrialJournal(journal_file, true);
  result.dropped_partial_line = journal.dropped_partial_line;
  std::set<std::size_t> done;
  for (const StudyTrialRecord& t : journal.trials) done.insert(CheckTrial(spec, t, journal_file.string(), true));

  const std::vector<StudyTrialKey> shard = ShardTrials(spec.grid, spec.shard);
  result.shard_trials = shard.size();
  std::vector<StudyTrialKey> todo;
  for (const StudyTrialKey& k : shard)
    if (!done.count(GridIndex(spec.grid, k))) todo.push_back(k);
  result.already_done = shard.size() - todo.size();

  std::vector<StudyTrialRecord> trials = std::move(journal.trials);
  if (!todo.empty()) {
    AsyncTrialJournal writer(journal_file);
    std::size_t count = result.already_done;
    const std::size_t total = shard.size();
    result.run = RunStudyTrials(scene, spec, todo, options.jobs, backend, options.stop,
                                [&](const StudyTrialRecord& t) {
                                  writer.Push(t);
                                  trials.push_back(t);
                                  ++count;
                                  if (options.progress) {
                                    char line[256];
                                    std::snprintf(line, sizeof line, "[%zu/%zu] play %s %s run %d: %s, %.3f s, %llu iterations\n",
                                                  count, total, PlayLevelText(t.play).c_str(), t.variant.c_str(), t.run,
                                                  ToString(t.status).c_str(), t.time_s,
                                                  static_cast<unsigned long long>(t.iterations));
                                    *options.progress << line << std::flush;
                                  }
                                });
    writer.Close();  // every finished trial on disk before the summaries
  }
  result.interrupted = options.stop.Interrupted();
  result.remaining = todo.size() - result.run.finished;

  const auto outputs_began = Clock::now();
  double total_s = 0.0;
  for (const StudyTrialRecord& t : trials) total_s += t.total_s;
  StudyOutputs outputs =
      WriteStudyOutputs(spec, std::move(trials), dir, options.charts, spec.ompl_log, total_s, &result.warnings);
  result.files = std::move(outputs.files);
  const auto end = Clock::now();
  result.outputs_s = std::chrono::duration<double>(end - outputs_began).count();
  result.wall_s = std::chrono::duration<double>(end - began).count();
  return result;
}

}  // namespace nudge

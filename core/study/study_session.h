#pragma once
// Running a study into its folder, resumably (`nudge study`):
//   1. DIR is created; an existing DIR/study.json must hold the same arguments (else
//      InputError naming each differing option: the caller exits 2), then study.json is
//      (re)written;
//   2. DIR/trials.jsonl is read (a partial last line from a kill is cut off) and every
//      trial in it is checked against the study (core/study/study_directory.h CheckTrial);
//   3. the shard's trials not in it run (core/study/study_runner.h), each appended to the
//      journal as it finishes (written and fsync'ed, in order, by the journal's own thread:
//      core/study/study_journal.h AsyncTrialJournal; all of it on disk before step 4);
//   4. the summaries, charts and OMPL log are written from every trial in the journal,
//      also after an interrupt (then of the trials that exist).
// Rerunning after a kill or an interrupt therefore runs exactly the missing trials.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/study/study_directory.h"
#include "core/study/study_runner.h"
#include "core/study/study_spec.h"

namespace nudge {

struct StudySessionOptions {
  std::filesystem::path dir;
  int jobs = 1;
  StopSignal stop;  ///< the interrupt (a study has no deadline of its own)
  std::ostream* progress = nullptr;  ///< one line per finished trial; null: silent
  ChartWriter charts;                ///< empty: no charts
};

struct StudySessionResult {
  std::size_t shard_trials = 0;  ///< trials of this shard
  std::size_t already_done = 0;  ///< found in the journal
  StudyRunStats run;             ///< this call's trials
  bool interrupted = false;
  bool dropped_partial_line = false;
  std::size_t remaining = 0;     ///< shard trials still missing afterwards
  std::vector<std::string> files;
  std::vector<std::string> warnings;
  double outputs_s = 0.0;        ///< writing the summaries, charts and log
  double wall_s = 0.0;           ///< the whole call
};

/// Runs the study of `spec` (its scene loaded as `scene`) into options.dir (see the
/// header comment). Throws InputError for a DIR that holds another study or a broken
/// journal, std::filesystem::filesystem_error when a file cannot be written.
StudySessionResult RunStudy(const Scene& scene, const StudySpec& spec, const StudySessionOptions& options,
                            const StudyBackend& backend);

}  // namespace nudge

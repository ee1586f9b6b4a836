#pragma once
// DIR/trials.jsonl, the study's journal: one line per finished trial
// (core/study/study_trial_record.h), appended as each trial finishes. Each line goes to the
// file in one write(2) of the whole line and is fsync'ed before Append returns, so a
// killed study leaves every reported line on disk and at most one partial last line (no
// final newline). Reading drops such a line (and cuts it off the file, so that the next
// append starts on a fresh line); a complete line that is not a trial is an error.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

#include "core/study/study_trial_record.h"

namespace nudge {

struct JournalContents {
  std::vector<StudyTrialRecord> trials;  ///< in file order
  bool dropped_partial_line = false;
};

/// Reads `file` (a missing file reads as empty). With `repair`, a partial last line is
/// cut off the file. Throws InputError naming the file and line for a complete line that
/// is not a trial.
JournalContents ReadTrialJournal(const std::filesystem::path& file, bool repair);

/// Appends trial lines to a journal; thread-safe.
class TrialJournalWriter {
 public:
  /// Opens (creates) `file` for appending; throws std::filesystem::filesystem_error.
  explicit TrialJournalWriter(const std::filesystem::path& file);
  ~TrialJournalWriter();
  TrialJournalWriter(const TrialJournalWriter&) = delete;
  TrialJournalWriter& operator=(const TrialJournalWriter&) = delete;

  /// Writes the line and fsyncs; throws std::filesystem::filesystem_error on failure.
  void Append(const StudyTrialRecord& record);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::mutex mutex_;
};

/// A TrialJournalWriter on its own thread: Push() queues the line and returns at once; the
/// thread writes and fsyncs each line in order (so a trial's fsync overlaps the next
/// trial instead of delaying it). Close() (and the destructor) writes what is queued and
/// waits; Close() rethrows the first write error. A kill loses the queued lines as it
/// loses running trials: they are rerun on resume.
class AsyncTrialJournal {
 public:
  explicit AsyncTrialJournal(const std::filesystem::path& file);
  ~AsyncTrialJournal();
  AsyncTrialJournal(const AsyncTrialJournal&) = delete;
  AsyncTrialJournal& operator=(const AsyncTrialJournal&) = delete;

  /// Queues the line; throws the writer's error if it already failed.
  void Push(const StudyTrialRecord& record);
  void Close();

 private:
  void Loop();

  TrialJournalWriter writer_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<StudyTrialRecord> queue_;
  bool closing_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace nudge

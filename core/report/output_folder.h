#pragma once
// A run's output folder (`-o DIR` of nudge plan, min-play, study and study merge), held by
// the run from before it touches anything in it to its end, so that two runs never write
// into one folder at once (two `nudge plan -o out` started together used to leave the
// report.json of one and the pictures of the other):
// - DIR must be a folder or a path that can be made one: an existing file, or a symbolic
//   link to nothing (on DIR or a folder above it), is refused with a message saying so.
// - A missing DIR is created, with its missing parents.
// - The run takes an exclusive, non-blocking flock(2) on DIR/.nudge-lock (created when
//   missing) and writes its pid into it, so that a second run into DIR fails at once
//   naming the holder. The kernel releases the lock however the process ends (SIGKILL
//   too), so a killed run never leaves the folder locked; its lock file stays, unlocked,
//   and the next run takes it over.
// - At the end (the destructor) the run removes the lock file while still holding it, then
//   releases it, and removes the folders it created if they are empty: a run that fails
//   before writing leaves the folder as it found it, or no folder. Removing the file is
//   safe because a run that gets the lock checks that DIR/.nudge-lock still names the
//   file it locked and starts over if not (the holder removed it in between).
// - On a file system without flock (some network file systems) the run goes on unlocked
//   and Warning() says so.

#include <filesystem>
#include <string>
#include <vector>

namespace nudge {

class OutputFolder {
 public:
  /// The lock file's name inside the folder.
  static constexpr const char* kLockFile = ".nudge-lock";

  /// Checks, creates and locks `dir` (see above). Throws InputError (key "--output") that
  /// names the folder when it cannot be used or another run holds it, and then leaves
  /// nothing behind.
  explicit OutputFolder(std::filesystem::path dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& Dir() const { return dir_; }
  /// Empty, or why the folder is not locked.
  const std::string& Warning() const { return warning_; }

 private:
  void Lock();
  void Release() noexcept;

  std::filesystem::path dir_;
  std::vector<std::filesystem::path> created_;  ///< folders this run made, innermost first
  int fd_ = -1;                                 ///< the open lock file
  std::string warning_;
};

}  // namespace nudge

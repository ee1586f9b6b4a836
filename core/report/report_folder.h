#pragma once
// The files one run of `nudge plan` or `nudge min-play` writes into its report folder
// (`-o DIR`), written so that the folder never mixes two runs:
// - Stage() holds a file's text; Commit() writes every staged file to a temporary name
//   (core/util/atomic_file.h) and only when all of them are written renames them into place,
//   `report.json` last. A failure while writing removes the temporaries and leaves the
//   folder as it was (a rename failing, which within one folder takes a broken file
//   system, would leave the files renamed before it).
// - The folder keeps a manifest, `.nudge-files`, of the files nudge's last run wrote there.
//   After the renames, Commit() removes each file the earlier manifest lists that this run
//   did not stage (a part's path.csv or picture from an earlier run, a report.html that
//   --no-pictures would otherwise leave showing the old run), then writes the new manifest.
//   Files nudge did not write (a user's notes) are never touched; names in the manifest
//   that are not plain file names are ignored.
// - Nor are they replaced: a file the run would write that is in the folder but not in
//   the manifest (a user's own report.html) is refused, naming it. Claim() checks the
//   names a run will write before it starts, so it is refused before anything is written;
//   Commit() and Record() check each file again before writing it.
// - Record() adds files the run writes itself after Commit (the renderer's pictures, each
//   written atomically and listed before it is written) to the manifest, so the next run
//   can remove them in turn, even those of a run killed while it rendered.
// The folder is one run's while the run holds it (core/report/output_folder.h): the manifest is
// read once, when the ReportFolder is made.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace nudge {

class ReportFolder {
 public:
  /// The manifest's file name inside the folder.
  static constexpr const char* kManifest = ".nudge-files";

  /// `dir` must exist; its manifest is read here.
  explicit ReportFolder(std::filesystem::path dir);

  /// Throws InputError (key "--output") naming the first of `names` (plain file names)
  /// that is in the folder but not in its manifest: nudge did not write it.
  void Claim(const std::vector<std::string>& names) const;

  /// Holds `text` as the content of DIR/name (a plain file name); a second Stage of the same
  /// name replaces the text.
  void Stage(const std::string& name, std::string text);

  /// Writes the staged files (see above). Throws InputError as Claim does, before writing
  /// anything, and std::filesystem::filesystem_error naming the file that could not be
  /// written.
  void Commit();

  /// Adds files about to be written into the folder after Commit to the manifest and
  /// rewrites it. Throws InputError as Claim does for a file this run has not written.
  void Record(const std::vector<std::filesystem::path>& files);

  /// The names the manifest in `dir` lists (empty when there is none).
  static std::vector<std::string> ReadManifest(const std::filesystem::path& dir);

 private:
  void WriteManifest() const;

  std::filesystem::path dir_;
  std::vector<std::string> earlier_;  ///< the manifest as the run found it
  std::vector<std::pair<std::string, std::string>> staged_;
  std::vector<std::string> written_;  ///< what this run wrote, in order
};

}  // namespace nudge

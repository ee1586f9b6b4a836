#pragma once
// Writing a file so that readers never see it half-written: the text goes to a temporary
// file in the same folder (".NAME.tmp-PID"), is flushed and closed, and is renamed over
// NAME (rename(2) replaces atomically on one file system). On failure the temporary is
// removed and the old NAME, if any, is untouched.

#include <filesystem>
#include <string_view>

namespace nudge {

/// Writes `text` to `file` atomically (see above). The folder must exist. Throws
/// std::filesystem::filesystem_error naming the file when writing or renaming fails.
void WriteFileAtomically(const std::filesystem::path& file, std::string_view text);

/// WriteFileAtomically in two halves, for writing several files as one (core/report/report_folder.h):
/// the first writes, flushes and closes the temporary file next to `file` and returns its
/// path (on failure it removes it and throws as above); the second renames it over `file`
/// (on failure it removes it and throws).
std::filesystem::path WriteTemporaryFor(const std::filesystem::path& file, std::string_view text);
void RenameIntoPlace(const std::filesystem::path& temp, const std::filesystem::path& file);

}  // namespace nudge

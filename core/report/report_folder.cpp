#include "core/report/report_folder.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <system_error>

#include "core/util/atomic_file.h"
#include "core/util/input_error.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

/// A name the manifest may list: one path component, not hidden, not "." or "..".
bool IsPlainFileName(const std::string& name) {
  return !name.empty() && name[0] != '.' && name.find('/') == std::string::npos &&
         name.find('\n') == std::string::npos && name.find('\0') == std::string::npos;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

ReportFolder::ReportFolder(fs::path dir) : dir_(std::move(dir)), earlier_(ReadManifest(dir_)) {}

void ReportFolder::Claim(const std::vector<std::string>& names) const {
  for (const std::string& name : names) {
    if (Contains(earlier_, name) || Contains(written_, name)) continue;
    std::error_code ec;
    // symlink_status: a link of the user's counts as theirs, whatever it points to.
    if (fs::symlink_status(dir_ / name, ec).type() == fs::file_type::not_found) continue;
    throw InputError("", std::nullopt, "--output",
                     (dir_ / name).string() + " exists and nudge did not write it (it is not in " +
                         (dir_ / kManifest).string() + "): move it away, or choose another folder");
  }
}

void ReportFolder::Stage(const std::string& name, std::string text) {
  for (auto& [n, t] : staged_)
    if (n == name) {
      t = std::move(text);
      return;
    }
  staged_.emplace_back(name, std::move(text));
}

void ReportFolder::Commit() {
  // report.json last: whoever sees the new report finds the files it describes.
  std::stable_partition(staged_.begin(), staged_.end(),
                        [](const auto& f) { return f.first != "report.json"; });
  std::vector<std::string> names;
  for (const auto& staged : staged_) names.push_back(staged.first);
  Claim(names);
  std::vector<fs::path> temps;
  try {
    for (const auto& [name, text] : staged_) temps.push_back(WriteTemporaryFor(dir_ / name, text));
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& t : temps) fs::remove(t, ignored);
    throw;
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    try {
      RenameIntoPlace(temps[i], dir_ / staged_[i].first);
    } catch (...) {
      std::error_code ignored;
      for (std::size_t j = i + 1; j < temps.size(); ++j) fs::remove(temps[j], ignored);
      throw;
    }
    written_.push_back(staged_[i].first);
  }
  staged_.clear();
  for (const std::string& name : earlier_) {
    if (!IsPlainFileName(name) || Contains(written_, name)) continue;
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(dir_ / name, ec))) fs::remove(dir_ / name, ec);
  }
  WriteManifest();
}

void ReportFolder::Record(const std::vector<fs::path>& files) {
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    if (!IsPlainFileName(name) || Contains(written_, name)) continue;
    Claim({name});
    written_.push_back(name);
  }
  WriteManifest();
}

std::vector<std::string> ReportFolder::ReadManifest(const fs::path& dir) {
  std::vector<std::string> names;
  std::ifstream in(dir / kManifest, std::ios::binary);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') names.push_back(line);
  return names;
}

void ReportFolder::WriteManifest() const {
  std::string text =
      "# The files nudge's last run wrote into this folder; the next run replaces or removes "
      "them (and only them).\n";
  for (const std::string& name : written_) text += name + "\n";
  WriteFileAtomically(dir_ / kManifest, text);
}

}  // namespace nudge

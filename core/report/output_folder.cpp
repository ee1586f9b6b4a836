#include "core/report/output_folder.h"

#include <cerrno>
#include <cstring>
#include <optional>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/util/input_error.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Refuse(const std::string& message) {
  throw InputError("", std::nullopt, "--output", message);
}

/// The innermost of `dir` and the folders above it that is a symbolic link to nothing.
std::optional<fs::path> DanglingLink(const fs::path& dir) {
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(p, ec)) && fs::status(p, ec).type() == fs::file_type::not_found)
      return p;
    if (p == p.parent_path()) break;
  }
  return std::nullopt;
}

/// The pid the holder wrote into its lock file, or "" when it has not yet.
std::string HolderPid(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  std::string pid;
  for (ssize_t i = 0; i < n && text[i] >= '0' && text[i] <= '9'; ++i) pid += text[i];
  return pid;
}

bool SameFile(int fd, const fs::path& path) {
  struct stat held {}, named {};
  return fstat(fd, &held) == 0 && stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
         held.st_ino == named.st_ino;
}

}  // namespace

OutputFolder::OutputFolder(fs::path dir) : dir_(std::move(dir)) {
  if (const std::optional<fs::path> link = DanglingLink(dir_)) {
    std::error_code ec;
    const fs::path target = fs::read_symlink(*link, ec);
    Refuse(link->string() + " is a symbolic link to " + target.string() +
           ", which does not exist: create that folder, or remove the link");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(dir_, ec);
  if (fs::exists(status) && !fs::is_directory(status)) Refuse(dir_.string() + " exists and is not a folder");
  if (ec && ec != std::errc::no_such_file_or_directory)
    Refuse("cannot use " + dir_.string() + ": " + ec.message());
  for (fs::path p = dir_; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    created_.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir_, ec);
  if (ec) {
    Release();
    Refuse("cannot create " + dir_.string() + ": " + ec.message());
  }
  try {
    Lock();
  } catch (...) {
    Release();
    throw;
  }
}

OutputFolder::~OutputFolder() { Release(); }

void OutputFolder::Lock() {
  const fs::path file = dir_ / kLockFile;
  // Bounded: each retry means a holder removed the file between our open and our flock,
  // which a holder does once, at its end.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) Refuse("cannot create the lock file " + file.string() + ": " + std::strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      if (error == EWOULDBLOCK) {
        const std::string pid = HolderPid(fd);
        close(fd);
        Refuse(dir_.string() + " is in use by another nudge run" + (pid.empty() ? "" : " (pid " + pid + ")") +
               ": wait for it to end, or choose another folder");
      }
      if (error == ENOLCK || error == EOPNOTSUPP || error == ENOSYS || error == EINVAL) {
        fd_ = fd;
        warning_ = "the file system of " + dir_.string() + " cannot lock files (" + std::strerror(error) +
                   "): a second run into it at the same time would mix its files with this run's";
        return;
      }
      close(fd);
      Refuse("cannot lock " + file.string() + ": " + std::strerror(error));
    }
    if (!SameFile(fd, file)) {
      close(fd);
      continue;
    }
    fd_ = fd;
    const std::string pid = std::to_string(getpid()) + "\n";
    // For the message of a second run only: the lock holds whether or not this is written.
    [[maybe_unused]] const bool noted =
        ftruncate(fd_, 0) == 0 && pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
    return;
  }
  Refuse("cannot lock " + file.string() + ": it keeps being replaced");
}

void OutputFolder::Release() noexcept {
  if (fd_ >= 0) {
    unlink((dir_ / kLockFile).c_str());  // while holding it: see the header comment
    close(fd_);
    fd_ = -1;
  }
  for (const fs::path& p : created_) {
    std::error_code ec;
    fs::remove(p, ec);  // only an empty folder: a folder holding anything stays
  }
  created_.clear();
}

}  // namespace nudge

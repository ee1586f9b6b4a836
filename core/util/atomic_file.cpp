#include "core/util/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <string>
#include <system_error>

#include <unistd.h>

namespace nudge {

namespace {

[[noreturn]] void Fail(const char* what, const std::filesystem::path& file,
                       const std::filesystem::path& temp, int error) {
  std::error_code ignored;
  std::filesystem::remove(temp, ignored);
  throw std::filesystem::filesystem_error(std::string("cannot ") + what, file, temp,
                                          std::error_code(error, std::generic_category()));
}

}  // namespace

std::filesystem::path WriteTemporaryFor(const std::filesystem::path& file, std::string_view text) {
  std::string name = ".";  // appended, not "." + string: GCC 12 warns on that falsely
  name += file.filename().string();
  name += ".tmp-";
  name += std::to_string(getpid());
  const std::filesystem::path temp = file.parent_path() / name;
  std::FILE* out = std::fopen(temp.c_str(), "wb");
  if (!out) Fail("create the temporary file", file, temp, errno);
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), out);
  const int write_error = written == text.size() ? 0 : errno;
  const bool flushed = std::fflush(out) == 0 && fsync(fileno(out)) == 0;
  const int flush_error = flushed ? 0 : errno;
  const bool closed = std::fclose(out) == 0;
  if (written != text.size()) Fail("write", file, temp, write_error ? write_error : EIO);
  if (!flushed) Fail("flush", file, temp, flush_error ? flush_error : EIO);
  if (!closed) Fail("close", file, temp, errno ? errno : EIO);
  return temp;
}

void RenameIntoPlace(const std::filesystem::path& temp, const std::filesystem::path& file) {
  if (std::rename(temp.c_str(), file.c_str()) != 0)
    Fail("rename the temporary file", file, temp, errno);
}

void WriteFileAtomically(const std::filesystem::path& file, std::string_view text) {
  RenameIntoPlace(WriteTemporaryFor(file, text), file);
}

}  // namespace nudge

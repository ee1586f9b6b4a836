#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <string>
#include <system_error>

#include <unistd.h>

namespace nudge {

void WriteFileAtomically(const std::filesystem::path& file, std::string_view text) {
  namespace fs = std::filesystem;
  const fs::path temp =
      file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(getpid()));
  auto fail = [&](const char* what, int error) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw fs::filesystem_error(std::string("cannot ") + what, file, temp,
                               std::error_code(error, std::generic_category()));
  };
  std::FILE* out = std::fopen(temp.c_str(), "wb");
  if (!out) fail("create the temporary file", errno);
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), out);
  const int write_error = written == text.size() ? 0 : errno;
  const bool flushed = std::fflush(out) == 0 && fsync(fileno(out)) == 0;
  const int flush_error = flushed ? 0 : errno;
  const bool closed = std::fclose(out) == 0;
  if (written != text.size()) fail("write", write_error ? write_error : EIO);
  if (!flushed) fail("flush", flush_error ? flush_error : EIO);
  if (!closed) fail("close", errno ? errno : EIO);
  if (std::rename(temp.c_str(), file.c_str()) != 0) fail("rename the temporary file", errno);
}

}  // namespace nudge

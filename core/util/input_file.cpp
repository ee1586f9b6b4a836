#include "core/util/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>

#include "core/util/input_error.h"

namespace nudge {
namespace {

/// What a non-regular file is, for "it is a ...".
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

}  // namespace

std::string ReadTextInput(const std::filesystem::path& file, const std::string& kind,
                          std::uintmax_t max_bytes) {
  const std::string name = file.string();
  const auto fail = [&](const std::string& why) -> std::string {
    throw InputError(name, std::nullopt, "", "cannot read " + kind + ": " + why);
  };
  const auto cap = [&] {
    const bool mib = max_bytes % (1u << 20) == 0;
    return "the " + std::to_string(mib ? max_bytes >> 20 : max_bytes) + (mib ? " MiB" : " bytes") +
           " a " + kind + " may hold";
  };
  struct stat info {};
  if (::stat(name.c_str(), &info) != 0) return fail(std::strerror(errno));
  if (!S_ISREG(info.st_mode))
    return fail("it is " + KindOf(info.st_mode) + ", not a regular file");
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > max_bytes)
    return fail("it holds " + std::to_string(size) + " bytes, more than " + cap());
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(errno != 0 ? std::strerror(errno) : "cannot open it");
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    // A file that grew since stat is held to the cap all the same.
    if (text.size() > max_bytes) return fail("it grew beyond " + cap() + " while it was read");
  }
  if (in.bad()) return fail("read error");
  return text;
}

}  // namespace nudge

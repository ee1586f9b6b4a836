#pragma once
// Reading a text input (a scene file, an OMPL.app .cfg) whole, safely: only a regular file
// is opened (checked with stat first, so a FIFO is never opened and cannot block, and
// /dev/zero, a socket or a folder is refused in words), and at most a stated size is read.

#include <cstdint>
#include <filesystem>
#include <string>

namespace nudge {

/// The largest scene file or .cfg nudge reads: real ones are a few kB (the meshes are
/// separate files).
inline constexpr std::uintmax_t kMaxTextInputBytes = 64u << 20;  // 64 MiB

/// The bytes of `file`. `kind` names it in messages ("scene file"). Throws InputError
/// naming the file when it is missing, not a regular file, unreadable or larger than
/// `max_bytes` (naming its size and the cap).
std::string ReadTextInput(const std::filesystem::path& file, const std::string& kind,
                          std::uintmax_t max_bytes = kMaxTextInputBytes);

}  // namespace nudge

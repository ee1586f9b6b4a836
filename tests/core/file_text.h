#pragma once
// The whole content of a file, for tests that check what was written.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace nudge::test {

/// The file's bytes; empty when it cannot be read.
inline std::string ReadFileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace nudge::test

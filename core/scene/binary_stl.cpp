#include "core/scene/binary_stl.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/util/isolated_call.h"

namespace nudge {
namespace {

constexpr std::uintmax_t kHeader = 84, kFacet = 50;
constexpr std::size_t kChunkFacets = 4096;

bool HasStlExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".stl";
}

}  // namespace

std::uint32_t PlainBinaryStlCount(const std::filesystem::path& file) {
  if (!HasStlExtension(file)) return 0;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) || ec) return 0;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size < kHeader) return 0;
  std::ifstream in(file, std::ios::binary);
  char head[kHeader];
  if (!in.read(head, sizeof head)) return 0;
  std::uint32_t n = 0;
  std::memcpy(&n, head + 80, 4);  // little-endian, as the format and this host
  return n > 0 && kHeader + kFacet * static_cast<std::uintmax_t>(n) == size ? n : 0;
}

bool ReadPlainBinaryStl(const std::filesystem::path& file,
                        const std::function<void(const std::array<float, 9>&)>& triangle) {
  const std::uint32_t n = PlainBinaryStlCount(file);
  if (n == 0) return false;
  std::ifstream in(file, std::ios::binary);
  if (!in.seekg(static_cast<std::streamoff>(kHeader))) return false;
  std::vector<char> chunk(kChunkFacets * kFacet);
  std::array<float, 9> corners{};
  for (std::uint32_t done = 0; done < n;) {
    // In this process, not a child that RunIsolated would kill: the loading's stop (the
    // command's deadline, Ctrl-C) is asked once a chunk, as RunIsolated asks it.
    IsolationStop::Current().ThrowIfStopped();
    const std::size_t facets = std::min<std::size_t>(kChunkFacets, n - done);
    if (!in.read(chunk.data(), static_cast<std::streamsize>(facets * kFacet))) return false;
    for (std::size_t f = 0; f < facets; ++f) {
      std::memcpy(corners.data(), chunk.data() + f * kFacet + 12, sizeof corners);  // after the normal
      for (float c : corners)
        if (!std::isfinite(c)) return false;
      triangle(corners);
    }
    done += static_cast<std::uint32_t>(facets);
  }
  return true;
}

}  // namespace nudge

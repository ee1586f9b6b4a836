#include "core/geometry/vertex_weld.h"

#include <bit>
#include <cstddef>

namespace nudge {
std::uint64_t MixBits(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

std::uint64_t PositionHash(const Eigen::Vector3d& p) {
  // Adding +0.0 turns -0.0 into +0.0, so coordinates that compare equal hash equal.
  return MixBits(std::bit_cast<std::uint64_t>(p.x() + 0.0) ^
                 MixBits(std::bit_cast<std::uint64_t>(p.y() + 0.0) ^ MixBits(std::bit_cast<std::uint64_t>(p.z() + 0.0))));
}

namespace {

constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

}  // namespace

void WeldByPosition(const std::vector<Eigen::Vector3d>& vertices, std::vector<std::uint32_t>& weld,
                    std::vector<Eigen::Vector3d>* unique) {
  const std::size_t n = vertices.size();
  std::size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  std::vector<std::uint32_t> slots(capacity, kEmpty);  // index of the first vertex there
  const std::size_t mask = capacity - 1;
  weld.resize(n);
  std::uint32_t next = 0;  // the index in `unique` of the next new position
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = vertices[i];
    for (std::size_t s = PositionHash(p) & mask;; s = (s + 1) & mask) {
      if (slots[s] == kEmpty) {
        slots[s] = static_cast<std::uint32_t>(i);
        weld[i] = unique ? next++ : static_cast<std::uint32_t>(i);
        if (unique) unique->push_back(p);
        break;
      }
      if (vertices[slots[s]] == p) {
        weld[i] = weld[slots[s]];
        break;
      }
    }
  }
}

}  // namespace nudge

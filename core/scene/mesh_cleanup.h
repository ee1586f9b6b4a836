#pragma once
// The cleanup of a triangle soup that the mesh loader (core/scene/mesh_loader.h) promises,
// apart from any file format: vertices merged by exact equality of their double
// coordinates (-0 == +0), degenerate triangles dropped, and a triangle on the same three
// merged vertices as one kept before either merged (the opposite winding: the first such
// copy set aside in TriangleMesh::reversed_copies) or dropped (the same winding).
//
// A triangle is degenerate when two of its corners are the same merged vertex or
// |(b - a) x (c - a)| <= 1e-12 * (longest edge)^2. The cross product of a triangle with
// collinear corners, computed in double from float input, is below ~1e-15 of that scale,
// so the test catches exactly collinear corners and repeated points, while a sliver whose
// height is 1e-12 of its length or more (well below float precision of the input) is kept.
//
// Linear time: vertices are merged and triangles de-duplicated with open-addressing hash
// tables of indices (no allocation per element).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"
#include "core/scene/mesh_loader.h"

namespace nudge {

/// Open-addressing hash set of indices into an array the caller owns (4 bytes a slot, no
/// allocation per element); the caller supplies hashes and equality. Grows at half load.
class IndexTable {
 public:
  static constexpr std::uint32_t kUnassigned = 0xFFFFFFFFu;

  explicit IndexTable(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.assign(capacity, kUnassigned);
  }

  /// The stored index whose element `matches`, else stores `candidate`; the bool tells
  /// whether it was stored. hash_of(i) gives the hash of stored element i (for growth).
  template <typename Matches, typename HashOf>
  std::pair<std::uint32_t, bool> FindOrInsert(std::uint64_t hash, std::uint32_t candidate,
                                              Matches&& matches, HashOf&& hash_of) {
    if (2 * (size_ + 1) > slots_.size()) Grow(hash_of);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
      if (slots_[i] == kUnassigned) {
        slots_[i] = candidate;
        ++size_;
        return {candidate, true};
      }
      if (matches(slots_[i])) return {slots_[i], false};
    }
  }

 private:
  template <typename HashOf>
  void Grow(HashOf&& hash_of) {
    std::vector<std::uint32_t> old(2 * slots_.size(), kUnassigned);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (std::uint32_t index : old) {
      if (index == kUnassigned) continue;
      std::size_t i = hash_of(index) & mask;
      while (slots_[i] != kUnassigned) i = (i + 1) & mask;
      slots_[i] = index;
    }
  }

  std::vector<std::uint32_t> slots_;
  std::size_t size_ = 0;
};

/// Builds one cleaned TriangleMesh from vertices and triangles given one at a time.
class MeshCleaner {
 public:
  /// `file` names the mesh in the errors; `corner_estimate` is three times the triangles
  /// expected (for the reservations).
  MeshCleaner(std::filesystem::path file, std::size_t corner_estimate);

  /// The index of the merged vertex at `p`, added when no vertex so far is equal to it.
  /// Throws InputError past 2^32 - 2 vertices.
  std::uint32_t AddVertex(const Eigen::Vector3d& p);

  /// Adds the triangle on the merged vertices `t` (indices AddVertex returned), unless it
  /// is degenerate or repeats one added before; counts which into `stats`
  /// (triangles_read excepted: the caller counts what it reads). Throws InputError past
  /// 2^32 - 2 triangles kept.
  void AddTriangle(const std::array<std::uint32_t, 3>& t, MeshLoadStats& stats);

  /// The triangles kept so far.
  std::size_t TriangleCount() const { return mesh_.triangles.size(); }

  /// The mesh: the kept triangles and their reversed copies on only the vertices they use,
  /// renumbered in first-use order. Frees the hash tables first; the cleaner is spent.
  TriangleMesh Finish() &&;

 private:
  std::filesystem::path file_;
  std::vector<Eigen::Vector3d> vertices_;  // merged, possibly unused by kept triangles
  TriangleMesh mesh_;                      // triangles and reversed copies on vertices_
  IndexTable vertex_table_;
  IndexTable triangle_table_;
  std::vector<bool> has_reversed_copy_;    // per kept triangle
};

}  // namespace nudge

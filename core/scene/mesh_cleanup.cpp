#include "core/scene/mesh_cleanup.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "core/geometry/vertex_weld.h"
#include "core/util/input_error.h"

namespace nudge {
namespace {

constexpr double kDegenerateRelativeArea = 1e-12;
constexpr std::uint32_t kUnassigned = IndexTable::kUnassigned;

std::uint64_t Mix(std::uint64_t h) { return MixBits(h); }

std::uint64_t HashPoint(const Eigen::Vector3d& p) { return PositionHash(p); }

/// Sorted corner indices of a triangle, for duplicate detection.
struct TriangleKey {
  std::uint32_t a, b, c;
  bool operator==(const TriangleKey&) const = default;
};

std::uint64_t HashTriangle(const TriangleKey& k) {
  return Mix((static_cast<std::uint64_t>(k.a) << 32 | k.b) ^ Mix(k.c));
}

/// The sorted key and the winding relative to it (true: an odd permutation of it).
std::pair<TriangleKey, bool> CanonicalTriangle(const std::array<std::uint32_t, 3>& t) {
  // Rotate the smallest index first; rotations keep the winding.
  std::array<std::uint32_t, 3> r = t;
  if (t[1] < t[0] && t[1] < t[2])
    r = {t[1], t[2], t[0]};
  else if (t[2] < t[0] && t[2] < t[1])
    r = {t[2], t[0], t[1]};
  const bool odd = r[2] < r[1];
  if (odd) return {{r[0], r[2], r[1]}, true};
  return {{r[0], r[1], r[2]}, false};
}

bool IsDegenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d bc = c - b;
  const double longest2 = std::max({ab.squaredNorm(), ac.squaredNorm(), bc.squaredNorm()});
  return ab.cross(ac).norm() <= kDegenerateRelativeArea * longest2;
}

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& message) {
  throw InputError(file.string(), std::nullopt, "", message);
}

}  // namespace

// A closed triangle mesh has about half as many vertices as triangles; soups (STL) more.
MeshCleaner::MeshCleaner(std::filesystem::path file, std::size_t corner_estimate)
    : file_(std::move(file)), vertex_table_(corner_estimate / 6), triangle_table_(corner_estimate / 3) {
  vertices_.reserve(corner_estimate / 6);
  mesh_.triangles.reserve(corner_estimate / 3);
}

std::uint32_t MeshCleaner::AddVertex(const Eigen::Vector3d& p) {
  if (vertices_.size() >= kUnassigned - 1) Fail(file_, "too many vertices (over 2^32)");
  const auto vertex_hash = [&](std::uint32_t i) { return HashPoint(vertices_[i]); };
  const auto [index, inserted] = vertex_table_.FindOrInsert(
      HashPoint(p), static_cast<std::uint32_t>(vertices_.size()),
      [&](std::uint32_t i) { return vertices_[i] == p; }, vertex_hash);
  if (inserted) vertices_.push_back(p);
  return index;
}

void MeshCleaner::AddTriangle(const std::array<std::uint32_t, 3>& t, MeshLoadStats& stats) {
  std::vector<std::array<std::uint32_t, 3>>& kept = mesh_.triangles;
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
      IsDegenerate(vertices_[t[0]], vertices_[t[1]], vertices_[t[2]])) {
    ++stats.degenerate_dropped;
    return;
  }
  const auto triangle_hash = [&](std::uint32_t i) {
    return HashTriangle(CanonicalTriangle(kept[i]).first);
  };
  // Not a structured binding: the lambda below captures key (clang 14 cannot).
  const std::pair<TriangleKey, bool> canonical = CanonicalTriangle(t);
  const TriangleKey key = canonical.first;
  const bool odd = canonical.second;
  const auto [index, inserted] = triangle_table_.FindOrInsert(
      HashTriangle(key), static_cast<std::uint32_t>(kept.size()),
      [&](std::uint32_t i) { return CanonicalTriangle(kept[i]).first == key; },
      triangle_hash);
  if (!inserted) {
    if (CanonicalTriangle(kept[index]).second != odd) {
      ++stats.opposite_duplicates_merged;
      // The first reversed copy is set aside for the shell analysis (two touching
      // solids hold one copy each: core/geometry/triangle_mesh.h).
      if (!has_reversed_copy_[index]) {
        has_reversed_copy_[index] = true;
        mesh_.reversed_copies.push_back(t);
      }
    } else {
      ++stats.exact_duplicates_dropped;
    }
    return;
  }
  if (kept.size() >= kUnassigned - 1) Fail(file_, "too many triangles (over 2^32)");
  kept.push_back(t);
  has_reversed_copy_.push_back(false);
}

TriangleMesh MeshCleaner::Finish() && {
  vertex_table_ = IndexTable(0);
  triangle_table_ = IndexTable(0);
  has_reversed_copy_ = {};
  // Keep only the vertices kept triangles use, renumbered in first-use order.
  std::vector<std::uint32_t> renumber(vertices_.size(), kUnassigned);
  mesh_.vertices.reserve(vertices_.size());
  for (auto& t : mesh_.triangles)
    for (std::uint32_t& i : t) {
      if (renumber[i] == kUnassigned) {
        renumber[i] = static_cast<std::uint32_t>(mesh_.vertices.size());
        mesh_.vertices.push_back(vertices_[i]);
      }
      i = renumber[i];
    }
  for (auto& t : mesh_.reversed_copies)  // on the vertices of a kept triangle
    for (std::uint32_t& i : t) i = renumber[i];
  return std::move(mesh_);
}

}  // namespace nudge

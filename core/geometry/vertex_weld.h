#pragma once
// Vertices welded by exact position (-0 == +0), in linear time: an open-addressing hash
// table of indices (4 bytes a slot), where the collision trees, the shell analysis and the
// convex decomposition each used a std::map of coordinates before (issue 21: three such
// welds of every mesh of a 5-million-triangle assembly).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace nudge {

/// splitmix64's finaliser: the bits of h mixed, for hash tables of indices.
std::uint64_t MixBits(std::uint64_t h);

/// A hash of a position under which coordinates that compare equal (-0 and +0) hash equal.
std::uint64_t PositionHash(const Eigen::Vector3d& p);

/// For each vertex, the index of the first vertex at the same position (equal doubles), in
/// `weld`; the first of each position, in order, appended to `unique` when given (so that
/// weld[i] indexes `unique` instead). What a std::map from coordinates to the first index
/// gave, for finite coordinates.
void WeldByPosition(const std::vector<Eigen::Vector3d>& vertices, std::vector<std::uint32_t>& weld,
                    std::vector<Eigen::Vector3d>* unique = nullptr);

}  // namespace nudge

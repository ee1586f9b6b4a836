#pragma once
// A binary STL read without assimp, for the one case that is most of a big assembly's
// loading time (issue 21: 167 STL files of 4.9 million triangles spent about 5 s of CPU in
// a forked assimp reader each, plus the page faults of every fork): a file named .stl of
// exactly 84 + 50 n bytes, n > 0. That is the file assimp 5.2 reads as binary STL whatever
// its header says (its STL importer is chosen by the extension, and the exact size decides
// binary before any `solid`): one mesh of n faces {3i, 3i+1, 3i+2} under an identity node,
// each corner three little-endian floats after the facet normal, the 2 attribute bytes
// ignored. Reading such a file cannot crash (every read is bounds-checked against the
// size), so it needs no isolation.
//
// Anything else (another extension or size, a failed read, a non-finite coordinate)
// returns false, and the caller reads the file through assimp as before, which gives the
// errors it always gave.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace nudge {

/// The count of a plain binary STL (above), or 0 when `file` is not one.
std::uint32_t PlainBinaryStlCount(const std::filesystem::path& file);

/// Calls `triangle` with the nine corner coordinates of every facet in file order (about
/// 200 KB of the file in memory at a time). False when the file is not a plain binary STL,
/// cannot be read to its end, or holds a non-finite coordinate: the caller then discards
/// what it was given. Throws StopRequested once the thread's IsolationStop is reached
/// (asked once a chunk; core/util/isolated_call.h).
bool ReadPlainBinaryStl(const std::filesystem::path& file,
                        const std::function<void(const std::array<float, 9>&)>& triangle);

}  // namespace nudge

#pragma once
// Measuring what loading a scene costs in memory: a generated closed mesh of about N
// triangles (a UV sphere as binary STL), a scene file around it, and the peak resident
// memory of nudge::LoadScene (YAML, assimp, mesh cleaning: everything before collision
// structures) in a forked child, so the peak is the loading's alone. Used by
// `nudge-bench load` (tools/bench/load_benchmark.h) and the limits test
// (tests/tools/limits_test.cpp), which fails above a ceiling in bytes per triangle.

#include <cstddef>
#include <filesystem>
#include <string>

namespace nudge::bench {

/// Writes a closed UV sphere of radius `radius` about the origin with `rings` >= 2 rings
/// and `segments` >= 3 segments as a binary STL (normals left zero); returns its triangle
/// count, 2 (rings - 1) segments.
std::size_t WriteSphereStl(const std::filesystem::path& file, int rings, int segments, double radius);

/// Writes `dir`/`stem`.yaml: a scene (format 1, mm) whose robot has mesh `robot_mesh`,
/// starting at z = -40 and ending at z = 40, with one active part `ball` (play 1) of mesh
/// `part_mesh`; returns its path.
std::filesystem::path WriteSceneWithPart(const std::filesystem::path& dir, const std::string& stem,
                                         const std::filesystem::path& robot_mesh,
                                         const std::filesystem::path& part_mesh);

struct LoadMeasurement {
  long peak_rss_kb = -1;   ///< the child's peak resident memory (ru_maxrss); -1: it failed
  double seconds = 0.0;    ///< wall-clock time of the child, fork to exit
};

/// Loads `scene` with nudge::LoadScene in a forked child; the child fails (peak -1) unless
/// the scene's first part has `triangles` triangles.
LoadMeasurement MeasureSceneLoad(const std::filesystem::path& scene, std::size_t triangles);

}  // namespace nudge::bench

#pragma once
// What a big assembly costs (issue 21): `nudge-bench load --assembly` generates the
// gearbox-like assembly of tools/bench/benchmark_assembly.h and measures, each in a fresh
// child process (peak resident memory from wait4's ru_maxrss, so each peak is that stage
// sequence's alone):
// - check: LoadScene, the Bullet checker's build (the trees), the start and goal queries,
//   as `nudge check` does;
// - plan: the same, then SolveAndAnalyse as `nudge plan --no-pictures` runs it (search,
//   post-processing, the penetration-depth pass with its lazy convex decomposition), with
//   the seconds of each stage and the bodies the depth pass decomposed.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace nudge::bench {

struct AssemblyMeasurement {
  bool ok = false;
  long peak_rss_kb = 0;
  double load_s = 0.0;     ///< LoadScene
  double build_s = 0.0;    ///< the checker (collision trees)
  double check_s = 0.0;    ///< start and goal queries
  double search_s = 0.0;   ///< plan only: the search
  double post_s = 0.0;     ///< plan only: post-processing (the zeroing may decompose bodies)
  double depth_s = 0.0;    ///< plan only: the depth pass
  double total_s = 0.0;    ///< the child, fork to exit
  /// CPU seconds (user + system, the child's readers included): what a loaded machine
  /// does not inflate as it inflates the wall-clock figures above.
  double load_cpu_s = 0.0;
  double build_cpu_s = 0.0;
  double plan_cpu_s = 0.0;  ///< plan only: SolveAndAnalyse (search, post-processing, depth pass)
  double total_cpu_s = 0.0;
  int solved = 0;          ///< plan only: 1 when the reported status is solved
  int decomposed = 0;      ///< plan only: bodies the depth pass decomposed
  std::size_t decomposed_triangles = 0;
  int active_parts = 0;
  std::size_t triangles = 0;         ///< the robot's and every part's, as placed (as loaded)
  std::size_t unique_triangles = 0;  ///< of the distinct meshes (file and product selector)
};

/// Loads and checks `scene` in a forked child; with `plan`, plans it too (time limit
/// `time_limit_s`, seed `seed`).
AssemblyMeasurement MeasureAssembly(const std::filesystem::path& scene, bool plan, double time_limit_s,
                                    std::uint64_t seed);

}  // namespace nudge::bench

#include "tools/bench/load_benchmark.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "tools/bench/load_measurement.h"
#include "tools/bench/run_statistics.h"

namespace nudge::bench {
namespace {

struct Series {
  std::vector<double> peak_mib;
  std::vector<double> seconds;
};

/// `runs` loads of `scene`; false (and a message) when one failed.
bool Measure(const std::filesystem::path& scene, std::size_t triangles, int runs, Series& out) {
  for (int r = 0; r < runs; ++r) {
    const LoadMeasurement m = MeasureSceneLoad(scene, triangles);
    if (m.peak_rss_kb < 0) {
      std::fprintf(stderr, "nudge-bench load: loading %s failed\n", scene.c_str());
      return false;
    }
    out.peak_mib.push_back(static_cast<double>(m.peak_rss_kb) / 1024.0);
    out.seconds.push_back(m.seconds);
  }
  return true;
}

}  // namespace

int RunLoadBenchmark(const LoadBenchOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path() / ("nudge-bench-load-" + std::to_string(getpid()));
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "nudge-bench load: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  // A UV sphere has 2 (rings - 1) segments triangles: 1000 segments and the rings nearest
  // the count asked, met within 1000 (the option starts at 10^4: below that, the few
  // hundred KiB the resident size varies by between runs would be most of the difference).
  const int segments = 1000;
  const double ring_pairs = static_cast<double>(o.triangles) / (2.0 * segments);
  const int rings = static_cast<int>(std::lround(ring_pairs)) + 1;  // at least 6 (N >= 10^4)
  const std::size_t small = WriteSphereStl(dir / "small.stl", 4, 4, 10.0);
  const std::size_t big = WriteSphereStl(dir / "big.stl", rings, segments, 10.0);
  const fs::path robot = dir / "robot.stl";
  WriteSphereStl(robot, 4, 4, 1.0);
  const fs::path small_scene = WriteSceneWithPart(dir, "small", robot, dir / "small.stl");
  const fs::path big_scene = WriteSceneWithPart(dir, "big", robot, dir / "big.stl");
  const double file_mb = static_cast<double>(fs::file_size(dir / "big.stl")) / 1e6;

  Series base, load;
  const bool ok = Measure(small_scene, small, o.runs, base) && Measure(big_scene, big, o.runs, load);
  fs::remove_all(dir, ec);
  if (!ok) return 1;
  const double base_mib = Median(base.peak_mib), peak_mib = Median(load.peak_mib);
  const double per_triangle = (peak_mib - base_mib) * 1024.0 * 1024.0 / static_cast<double>(big - small);
  std::printf("Loading a scene with one part of %zu triangles (binary STL, %.1f MB), medians of %d runs,\n"
              "each in a fresh child process (nudge::LoadScene: YAML, assimp, mesh cleaning)\n\n",
              big, file_mb, o.runs);
  std::printf("| part | peak RSS (MiB) | over baseline (MiB) | bytes per triangle | mesh kept, computed (bytes per triangle) | load time (s) |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: |\n");
  std::printf("| %zu triangles (baseline) | %.1f | - | - | - | %.3f |\n", small, base_mib, Median(base.seconds));
  std::printf("| %zu triangles | %.1f | %.1f | %.0f | 24 | %.3f |\n", big, peak_mib, peak_mib - base_mib,
              per_triangle, Median(load.seconds));
  return 0;
}

void LoadCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("load", "Peak memory and time of loading a scene with a part of N triangles");
  command_->add_option("--triangles", options_.triangles, "About how many triangles the part has")
      ->check(CLI::Range(static_cast<std::size_t>(10000), static_cast<std::size_t>(100000000)));
  command_->add_option("--runs", options_.runs, "Loads per scene (medians are printed)")->check(CLI::PositiveNumber);
}

}  // namespace nudge::bench

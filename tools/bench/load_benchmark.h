#pragma once
// `nudge-bench load`: the peak memory and time of loading a scene whose one part has about
// N triangles (default 10^6; a generated UV sphere as binary STL, tools/bench/
// load_measurement.h), against a scene of the same shape with a 24-triangle part as
// baseline, each loaded R times (default 3) in a fresh child process. Prints the medians:
// peak resident memory, bytes per triangle over the baseline next to what the loaded mesh
// itself keeps (12 bytes of indices per triangle and 24 bytes per vertex, about half a
// vertex per triangle), and the load time. The files go to a scratch folder under the
// system's temporary directory, removed afterwards.
//
// With --assembly: the generated gearbox-like assembly of about 200 parts and 5 million
// triangles (--parts, --assembly-triangles), loaded and checked, then planned with the
// penetration-depth pass (--time-limit, --seed), R times each in a fresh child: medians
// of the load, check and plan times, of the depth pass's and of the peak resident memory,
// in bytes per triangle of the assembly as placed and of its distinct meshes, against
// issue 21's targets (load and check 20 s, 250 bytes per triangle, plan 60 s, depth
// pass 10 s).
// With --assembly --step: the same layout as STEP (one file, written through OCCT) and
// imported with `nudge import`, the figures the same, the triangle count OCCT's
// tessellation (--step-angular-deg) as loaded, and the write and import times first.
//
// Wiring (tools/bench/main.cpp): construct a LoadCommand, call Register(app) beside the
// other commands, and `if (load.Chosen()) return load.Run();` after parsing.

#include <cstddef>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct LoadBenchOptions {
  std::size_t triangles = 1000000;  ///< about; the sphere's count is printed
  int runs = 3;
  /// The generated gearbox-like assembly instead (tools/bench/benchmark_assembly.h,
  /// tools/bench/assembly_measurement.h): load and check, then plan with the depth pass.
  bool assembly = false;
  std::size_t assembly_triangles = 5000000;
  std::size_t assembly_parts = 200;
  double time_limit_s = 60.0;
  std::uint64_t seed = 1;
  /// Where the assembly is written and kept; empty: a scratch folder, removed afterwards.
  std::string assembly_dir;
  /// With `assembly`: the same layout written as one STEP file through OCCT and brought in
  /// with `nudge import` (tools/bench/benchmark_assembly_step.h), then measured the same way.
  bool step = false;
  /// The STEP variant's tessellation angle (degrees) of every product. At the default size
  /// 3.75 degrees gives OCCT 7.6 5,571,470 distinct triangles (measured; the tori are most
  /// of them, the boxes stay at 12): the count as loaded is printed against the size asked.
  double step_angular_deg = 3.75;
};

int RunLoadBenchmark(const LoadBenchOptions& options);

class LoadCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const { return RunLoadBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  LoadBenchOptions options_;
};

}  // namespace nudge::bench

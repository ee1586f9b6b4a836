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
// Wiring (tools/bench/main.cpp): construct a LoadCommand, call Register(app) beside the
// other commands, and `if (load.Chosen()) return load.Run();` after parsing.

#include <cstddef>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct LoadBenchOptions {
  std::size_t triangles = 1000000;  ///< about; the sphere's count is printed
  int runs = 3;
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

#pragma once
// `nudge-bench study`: what the study machinery (core/study/study_session.h: study.json, the
// journal with one fsync per trial, scheduling, per-play-level checkers, summaries) costs
// on top of the trials themselves, and the throughput of --jobs 2 against --jobs 1.
//   overhead  a study of very short trials (iteration budget) with one job:
//             (wall time - sum of the trials' own time) / wall time; target < 2 %
//   jobs      the same study with 1 and 2 jobs: trials per second of the run loop;
//             target >= 1.8x on 2 cores. The load average (/proc/loadavg) is printed
//             before and after, since other work on the machine takes cores away.
// Charts are not drawn (render cost is the render benchmark's).
//
// Wiring (tools/bench/main.cpp): construct a StudyBenchCommand, call Register(app) beside
// the other commands, and `if (study.Chosen()) return study.Run();` after parsing.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct StudyBenchOptions {
  std::string scene;                ///< empty: the bundled slot-tab
  int trials = 40;                  ///< per measurement (split over two play levels)
  std::uint64_t max_iterations = 150;  ///< per trial
  std::uint64_t seed = 1;
  std::string json;                 ///< write the numbers here; empty: none
};

int RunStudyBenchmark(const StudyBenchOptions& options);

class StudyBenchCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const { return RunStudyBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  StudyBenchOptions options_;
};

}  // namespace nudge::bench

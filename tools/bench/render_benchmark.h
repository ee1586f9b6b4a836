#pragma once
// `nudge-bench render`: how long pictures take.
//   1. A generated scene of about `triangles` triangles (default 10^6: a robot, an active
//      and a passive part, each a finely tessellated torus, a quarter, a quarter and half
//      of the triangles; the passive one translucent, as in nudge's pictures) rendered at
//      width x height (1600 x 1200) with 4x multisampling through the OSMesa renderer:
//      the median of `repeats` renders (each uploads the meshes again, as the plan
//      pictures do), the first render (context warm-up and shader compilation included),
//      and the PNG encoding time. Target (issue 6): under 2 s a render.
//   2. With --plan-share: for each bundled scene (models/*/scene.yaml), `nudge plan`'s
//      work (search with the scene's settings and seed, post-processing) against the time
//      WritePlanPictures takes for its pictures and chart, and the pictures' share of the
//      total.
//
// Wiring (tools/bench/main.cpp): construct a RenderCommand, call Register(app) beside the
// other commands, and `if (render.Chosen()) return render.Run();` after parsing; link
// nudge-bench with nudge_render (tools/CMakeLists.txt).

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct RenderBenchOptions {
  std::int64_t triangles = 1'000'000;
  int width = 1600;
  int height = 1200;
  int samples = 4;
  int repeats = 3;
  bool plan_share = false;
  std::vector<std::string> scenes;  ///< for --plan-share; empty: every bundled scene
  double time_limit_s = 30.0;       ///< per plan
  std::string output_dir;           ///< where to leave the pictures (empty: a temporary folder)
};

/// Runs the benchmark and prints its results on stdout; returns 0, 2 on bad input, 4
/// when no renderer can be created.
int RunRenderBenchmark(const RenderBenchOptions& options);

class RenderCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const { return RunRenderBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  RenderBenchOptions options_;
};

}  // namespace nudge::bench

#pragma once
// `nudge render SCENE [--report DIR/report.json] [--at T] -o FILE.png`: one picture.
//   - without --report: the scene at start (every part at its original pose, the robot at
//     its start pose);
//   - with --report and --at T: the report's path at T (active parts at their offsets,
//     ghosts and arrows where displaced): T is a configuration index ("3"), a percentage
//     of the robot's path length ("40%") or a distance along it in the scene's unit
//     ("12.5mm"), interpolated between the stored configurations (core/path/path_position.h);
//   - with --report alone: the overview of the path (render/scene_views.h).
// --active NAME:PLAY must make the same parts active as the run that wrote the report
// (offsets are matched to the scene's active parts by name). --width and --height set
// the size (default 1600 x 1200).
//
// Exit codes: 0 written; 2 bad input (scene, report, index or option); 4 no renderer
// (OSMesa cannot create a context) or the file cannot be written.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/space/plan_result.h"
#include "core/scene/scene.h"
#include "tools/nudge/scene_options.h"

namespace nudge::cli {

class RenderCommand {
 public:
  /// Registers the subcommand and its options on `app`; the object must outlive parsing.
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  /// Runs it; returns the exit code.
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  SceneOptions scene_;
  std::string report_file_;
  std::optional<std::string> at_;
  std::string output_;
  int width_ = 1600;
  int height_ = 1200;
};

/// The path of a report.json, offsets ordered as `scene`'s active parts. A `nudge
/// min-play` report holds no path: its best common path, path.csv beside it, is read
/// instead. Throws InputError naming the file and key (e.g. "path[3].offsets") on a
/// malformed report or an active part with no offset in it.
Path ReadReportPath(const std::string& report_file, const Scene& scene);

}  // namespace nudge::cli

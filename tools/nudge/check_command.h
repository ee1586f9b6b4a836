#pragma once
// `nudge check SCENE`: reads a scene and prints what was read, so a designer can see that
// nudge understood the assembly: each part with its role, play, triangle count and world
// bounding box; the robot's start, goal and bounding radius; the sampling bounds and units;
// which meshes are open; whether start and goal are free (exit 3 when one touches a passive
// part, or an active part that no displacement within its play clears).

#include <string>

#include <CLI/CLI.hpp>

#include "tools/nudge/scene_options.h"

namespace nudge::cli {

class CheckCommand {
 public:
  /// Registers the subcommand and its options on `app`; the object must outlive parsing.
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  /// Runs it; returns the exit code.
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  SceneOptions scene_;
  std::string backend_ = "bullet";
};

}  // namespace nudge::cli

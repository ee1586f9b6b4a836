#pragma once
// Command-line options every scene-reading subcommand shares: the scene file and
// `--active NAME:PLAY` (repeatable), and loading the scene they name.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/scene/scene.h"
#include "core/space/stop_condition.h"

namespace nudge::cli {

struct SceneOptions {
  std::string scene_file;
  std::vector<std::string> active;  ///< raw NAME:PLAY values

  /// Adds SCENE and --active to a subcommand.
  void AddTo(CLI::App& command);
  /// Reads the scene and applies --active; throws nudge::InputError on bad input, and
  /// nudge::StopRequested when `stop` is reached while reading (core/scene/scene_loader.h).
  Scene Load(const StopSignal& stop = {}) const;
};

}  // namespace nudge::cli

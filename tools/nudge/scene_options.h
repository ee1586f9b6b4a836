#pragma once
// Command-line options every scene-reading subcommand shares: the scene file and
// `--active NAME:PLAY` (repeatable), `--suspects all:PLAY`, and loading the scene they name.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/scene/scene.h"
#include "core/space/stop_condition.h"

namespace nudge::cli {

struct SceneOptions {
  std::string scene_file;
  std::vector<std::string> active;  ///< raw NAME:PLAY values
  std::string suspects;             ///< raw `--suspects all:PLAY`, empty when not given

  /// Adds SCENE, --active and --suspects to a subcommand.
  void AddTo(CLI::App& command);
  /// Reads the scene and applies --suspects, then --active; throws nudge::InputError on bad input, and
  /// nudge::StopRequested when `stop` is reached while reading (core/scene/scene_loader.h).
  Scene Load(const StopSignal& stop = {}) const;
};

/// Adds `--suspects all:PLAY` (stored raw in `suspects`) to a subcommand.
void AddSuspectsOption(CLI::App& command, std::string& suspects);

}  // namespace nudge::cli

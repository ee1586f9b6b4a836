#pragma once
// Entry point for every command that reads a scene: a YAML scene or an OMPL.app .cfg,
// chosen by extension, then `--active NAME:PLAY` overrides applied.

#include <filesystem>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/util/stop_signal.h"

namespace nudge {

/// One `--active NAME:PLAY` from the command line.
struct ActiveOverride {
  std::string name;
  double play = 0.0;
};

/// Parses "NAME:PLAY" (PLAY a finite number >= 0; 0 makes the part passive). Throws
/// InputError with key "--active" on a malformed value.
ActiveOverride ParseActiveOverride(const std::string& text);

/// Sets each named part's play. Throws InputError naming the part when no part has that
/// name (listing the names that exist).
void ApplyActiveOverrides(Scene& scene, const std::vector<ActiveOverride>& overrides);

/// Parses `--suspects all:PLAY` (PLAY a finite number > 0): the play. Throws InputError with
/// key "--suspects" on anything else.
double ParseSuspectsAll(const std::string& text);

/// `--suspects all:PLAY`: every part gets this play except those the scene's
/// `suspects: {except: [...]}` names (Scene::suspects_except). Apply before --active, so
/// that `--active NAME:PLAY` still sets one part's play.
void ApplySuspectsAll(Scene& scene, double play);

/// Reads `.cfg` files with LoadOmplCfg, anything else with LoadSceneFile. `stop` ends the
/// reading (StopRequested) at the next mesh or within 100 ms of a mesh's parse
/// (core/util/isolated_call.h IsolationStop).
Scene LoadScene(const std::filesystem::path& file, const StopSignal& stop = {});

}  // namespace nudge

#pragma once
// Reads a YAML scene, format version 1 (../shared/SCENE-FORMAT.md), exactly: every key,
// unknown keys rejected, every error an InputError naming file, line and key
// (`scene.yaml:14: parts[1].play: must be a non-negative number, got "-2"`).
// Mesh paths are relative to the scene file; meshes are read with LoadMeshFile. Every
// number has the range of core/scene/input_ranges.h; the file is read with ReadTextInput
// (core/util/input_file.h: a regular file of at most 64 MiB). Before yaml-cpp parses it, the
// text passes the guards of core/scene/yaml_guards.h.

#include <filesystem>
#include <string>

#include "core/scene/scene.h"

namespace nudge {

Scene LoadSceneFile(const std::filesystem::path& file);

/// Parses YAML text as if it were the file `file_name` in `base_dir` (mesh paths resolve
/// against base_dir). LoadSceneFile reads the file and calls this.
Scene ParseSceneYaml(const std::string& text, const std::string& file_name,
                     const std::filesystem::path& base_dir);

}  // namespace nudge

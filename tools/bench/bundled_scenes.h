#pragma once
// The bundled scenes (models/*/scene.yaml) of the source tree nudge-bench was compiled
// from: what its benchmarks run when no scene is given.

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace nudge::bench {

/// models/ of the source tree nudge-bench was built from (NUDGE_SOURCE_DIR, tools/CMakeLists.txt).
inline std::filesystem::path BundledModelsDir() { return std::filesystem::path(NUDGE_SOURCE_DIR) / "models"; }

/// Every models/NAME/scene.yaml, sorted; empty when models/ is absent.
inline std::vector<std::string> BundledSceneFiles() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(BundledModelsDir(), ec))
    if (entry.is_directory() && std::filesystem::exists(entry.path() / "scene.yaml"))
      out.push_back((entry.path() / "scene.yaml").string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace nudge::bench

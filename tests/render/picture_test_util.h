#pragma once
// What the picture-writing tests share: a fresh scratch folder per test and pictures small
// enough to draw quickly.

#include <filesystem>
#include <string>

#include <unistd.h>

#include "render/plan_pictures.h"

namespace nudge::render::test {

/// An empty scratch folder for one test ("nudge_" + suite + "_" + name + "_" + pid).
inline std::filesystem::path FreshPictureDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nudge_" + suite + "_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// 400 x 300 pictures.
inline PlanPictureOptions SmallPictures() {
  PlanPictureOptions options;
  options.view.width = 400;
  options.view.height = 300;
  return options;
}

}  // namespace nudge::render::test

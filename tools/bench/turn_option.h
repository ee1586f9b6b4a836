#pragma once
// `--turn ROLL,PITCH,YAW` of `nudge-bench decoys` and `analysis`: every scene planned with
// its whole world turned by these degrees (core/scene/scene_motion.h, MovedScene), to check
// that the answers do not depend on the assembly lying along the world axes. The scene's
// README truth is used as it is: right for a scene closed round its robot (the moved bounds
// are larger, see MovedScene).

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/geometry/pose.h"
#include "core/scene/scene_motion.h"

namespace nudge::bench {

inline void AddTurnOption(CLI::App* command, std::vector<double>& rpy_deg) {
  command->add_option_function<std::string>(
      "--turn",
      [&rpy_deg](const std::string& text) {
        rpy_deg.clear();
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ',')) {
          std::size_t used = 0;
          double v = 0.0;
          try {
            v = std::stod(item, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used == 0 || used != item.size() || !std::isfinite(v))
            throw CLI::ValidationError("--turn", "'" + item + "' is not a number of degrees");
          rpy_deg.push_back(v);
        }
        if (rpy_deg.size() != 3) throw CLI::ValidationError("--turn", "needs ROLL,PITCH,YAW (three numbers), got '" + text + "'");
      },
      "ROLL,PITCH,YAW: turn each scene's whole world by these degrees first (world axes, as rpy_deg)");
}

/// `scene` turned by `rpy_deg` (three values), or as it is when there are none.
inline Scene TurnedScene(Scene scene, const std::vector<double>& rpy_deg) {
  if (rpy_deg.size() != 3) return scene;
  Pose X;
  X.rotation = RotationFromRpyDeg(rpy_deg[0], rpy_deg[1], rpy_deg[2]);
  return MovedScene(std::move(scene), X);
}

}  // namespace nudge::bench

#pragma once
// Reads an OMPL.app problem file (`.cfg`) as a scene: the `robot` mesh as the robot, the
// `world` mesh as one passive part named `world`, `start.*` and `goal.*` (axis-angle in
// radians), `volume.*` as bounds. The robot's reference point follows OMPL.app's
// convention (OmplAppReferencePoint), so the robot mesh is recentred on it.

#include <filesystem>

#include "core/scene/scene.h"

namespace nudge {

Scene LoadOmplCfg(const std::filesystem::path& file);

}  // namespace nudge

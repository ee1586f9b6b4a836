#pragma once
// Colours of the pictures: RGB in [0, 1] as shown on screen (sRGB values, no gamma
// handling) with an opacity, and the fixed colour of each role, so that every picture,
// legend and chart of nudge uses the same ones.

#include <algorithm>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "render/image.h"

namespace nudge::render {

struct Colour {
  double r = 0.0, g = 0.0, b = 0.0;
  double a = 1.0;  ///< opacity: 1 opaque, 0 invisible

  constexpr Colour WithAlpha(double alpha) const { return {r, g, b, alpha}; }
  Rgba8 ToRgba8() const {
    const auto c = [](double v) {
      return static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
    };
    return {c(r), c(g), c(b), c(a)};
  }
};

/// The role colours (issue 6): passive parts light grey and partly transparent, active
/// parts orange, the robot blue; ghosts are the same colours, more transparent.
struct Palette {
  static constexpr Colour kBackground{1.0, 1.0, 1.0, 1.0};
  static constexpr Colour kPassive{0.72, 0.73, 0.75, 0.45};
  static constexpr Colour kActive{1.0, 0.50, 0.05, 1.0};
  static constexpr Colour kActiveGhost{1.0, 0.50, 0.05, 0.30};
  static constexpr Colour kRobot{0.15, 0.38, 0.90, 1.0};
  static constexpr Colour kRobotGhost{0.15, 0.38, 0.90, 0.22};
  static constexpr Colour kArrow{0.80, 0.05, 0.10, 1.0};
  static constexpr Colour kTrace{0.05, 0.15, 0.45, 1.0};
  static constexpr Colour kRegion{0.10, 0.55, 0.25, 1.0};  ///< a removal goal's region
  static constexpr Colour kText{0.08, 0.08, 0.10, 1.0};
};

/// A passive part's colour: its own (the scene's `color`, which `nudge import` takes from
/// the CAD file) at the passive role's opacity `alpha`, else the passive role colour. The
/// robot and active parts always keep their role colours: the role is what a picture says.
inline Colour PassiveColour(const std::optional<Eigen::Vector3d>& own, double alpha = Palette::kPassive.a) {
  if (!own) return Palette::kPassive.WithAlpha(alpha);
  return {own->x(), own->y(), own->z(), alpha};
}

}  // namespace nudge::render

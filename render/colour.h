#pragma once
// Colours of the pictures: RGB in [0, 1] as shown on screen (sRGB values, no gamma
// handling) with an opacity, and the fixed colour of each role, so that every picture,
// legend and chart of nudge uses the same ones.

#include <algorithm>
#include <cstdint>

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

}  // namespace nudge::render

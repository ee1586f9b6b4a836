#pragma once
// Text and marks drawn over a rendered picture with Cairo and a real font (render/font.h):
// a title, labels pointing at world points (part names, displacements), a legend of the
// role colours and a scale bar in scene units.
//
// Layout: the title at the top left; the legend in the bottom-left corner and the scale
// bar (with the axis triad above it) in the bottom-right one, both inside the bottom band FrameMargins keeps free of
// framed geometry; each label in a white box near its anchor's projection, joined to it
// by a leader line, placed where it overlaps no earlier label and stays inside the image
// (when no place is free it takes the first candidate inside the image).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/camera.h"
#include "render/colour.h"
#include "render/image.h"

namespace nudge::render {

struct Label {
  Eigen::Vector3d anchor_W = Eigen::Vector3d::Zero();
  std::string text;      ///< first line, bold
  std::string detail;    ///< second line, regular (may be empty)
  Colour colour = Palette::kText;  ///< of the leader line and the anchor dot
};

struct LegendEntry {
  Colour colour;
  std::string text;
  bool line = false;  ///< shown as a line (a trace) rather than a filled square
};

struct Overlay {
  std::string title;
  std::string subtitle;
  std::vector<Label> labels;
  std::vector<LegendEntry> legend;
  bool scale_bar = true;
  /// A small triad of the world axes (+x, +y, +z as the camera sees them) above the scale
  /// bar, so that directions in words ("towards +x") can be read off the picture.
  bool axes = false;
  std::string units = "units";  ///< written after the scale bar's length
  /// World-space groups of points (e.g. an arrow's ends) whose projected box labels
  /// must not cover.
  std::vector<std::vector<Eigen::Vector3d>> keep_clear_W;
};

/// Where DrawOverlay put things, in pixels (x, y, width, height), for tests.
struct OverlayLayout {
  struct Box {
    double x = 0, y = 0, w = 0, h = 0;
  };
  Box legend;
  Box scale_bar;
  Box axes;
  double scale_bar_length = 0.0;  ///< in scene units
  double scale_bar_pixels = 0.0;
  std::vector<Box> labels;
};

/// Draws the overlay on `image`, rendered with `camera`. The scale bar's length is the
/// 1-2-5 number of scene units closest to a fifth of the image width (at the camera's
/// target depth for a perspective camera). Text size follows the image height (1200
/// pixels: 22-pixel labels).
OverlayLayout DrawOverlay(Image& image, const Overlay& overlay, const Camera& camera);

/// The 1-2-5 number (..., 0.1, 0.2, 0.5, 1, 2, 5, 10, ...) nearest to `value` (> 0) on a
/// log scale.
double NiceLength(double value);

}  // namespace nudge::render

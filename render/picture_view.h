#pragma once
// A picture ready to draw: the 3-D scene, the overlay of text over it, and the world
// points it was framed on (every one of them lies inside the image: tests check that
// nothing of them is clipped). RenderPicture draws both layers.

#include <vector>

#include <Eigen/Core>

#include "render/image.h"
#include "render/overlay.h"
#include "render/render_scene.h"
#include "render/renderer.h"

namespace nudge::render {

struct PictureView {
  RenderScene scene;
  Overlay overlay;
  std::vector<Eigen::Vector3d> framed_points_W;
};

/// Renders view.scene, then draws view.overlay over it (render/overlay.h).
Image RenderPicture(Renderer& renderer, const PictureView& view, const RenderSettings& settings = {});

}  // namespace nudge::render

#include "render/picture_view.h"

namespace nudge::render {

Image RenderPicture(Renderer& renderer, const PictureView& view, const RenderSettings& settings) {
  Image image = renderer.Render(view.scene, settings);
  DrawOverlay(image, view.overlay, view.scene.camera);
  return image;
}

}  // namespace nudge::render

#include "render/image.h"

namespace nudge::render {

Image::Image(int w, int h, Rgba8 fill) : width(w), height(h) {
  assert(w >= 0 && h >= 0);
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

}  // namespace nudge::render

#pragma once
// Internal to render/: Cairo drawing on an Image, and the sans-serif font found through
// fontconfig (DejaVu Sans when installed, Debian's fonts-dejavu-core). Include only from
// render/*.cpp.

#include <string>

#include <cairo.h>

#include "render/image.h"

namespace nudge::render {

/// A Cairo context drawing on `image` (copied into a Cairo surface on construction, back
/// into the image on destruction). The image must outlive the canvas.
class CairoCanvas {
 public:
  explicit CairoCanvas(Image& image);
  ~CairoCanvas();
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  cairo_t* get() const { return cr_; }

 private:
  Image& image_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

/// The font face of "DejaVu Sans" as fontconfig resolves it (a reference owned by the
/// process; do not destroy). Throws std::runtime_error when fontconfig finds no font.
cairo_font_face_t* SansFontFace(bool bold = false);

/// Sets the font and size (in pixels) on `cr`.
void UseSans(cairo_t* cr, double size_px, bool bold = false);

}  // namespace nudge::render

#include "render/cairo_canvas.h"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>

#include <cairo-ft.h>
#include <fontconfig/fontconfig.h>

#include "core/util/demand.h"
#include "render/font.h"

namespace nudge::render {
namespace {

constexpr const char* kFamily = "DejaVu Sans";

// The matched pattern for the family and weight; owned for the process's life.
FcPattern* MatchFont(bool bold) {
  FcPattern* pattern = FcPatternCreate();
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(kFamily));
  FcPatternAddInteger(pattern, FC_WEIGHT, bold ? FC_WEIGHT_BOLD : FC_WEIGHT_REGULAR);
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(nullptr, pattern, &result);
  FcPatternDestroy(pattern);
  if (match == nullptr || result != FcResultMatch)
    throw std::runtime_error("fontconfig finds no font for \"DejaVu Sans\" (install fonts-dejavu-core)");
  return match;
}

struct Fonts {
  FcPattern* regular = nullptr;
  FcPattern* bold = nullptr;
  cairo_font_face_t* regular_face = nullptr;
  cairo_font_face_t* bold_face = nullptr;
};

const Fonts& LoadedFonts() {
  static const Fonts fonts = [] {
    if (!FcInit()) throw std::runtime_error("fontconfig does not initialise");
    Fonts f;
    f.regular = MatchFont(false);
    f.bold = MatchFont(true);
    f.regular_face = cairo_ft_font_face_create_for_pattern(f.regular);
    f.bold_face = cairo_ft_font_face_create_for_pattern(f.bold);
    return f;
  }();
  return fonts;
}

}  // namespace

CairoCanvas::CairoCanvas(Image& image) : image_(image) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  NUDGE_DEMAND(cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS,
               "CairoCanvas: cairo cannot create a " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " surface");
  cairo_surface_flush(surface_);
  unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 c = image.At(x, y);
      // Premultiplied ARGB in native byte order.
      const auto pm = [&](std::uint8_t v) { return static_cast<std::uint32_t>((v * c.a + 127) / 255); };
      row[x] = (static_cast<std::uint32_t>(c.a) << 24) | (pm(c.r) << 16) | (pm(c.g) << 8) | pm(c.b);
    }
  }
  cairo_surface_mark_dirty(surface_);
  cr_ = cairo_create(surface_);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(cr_);
  cairo_surface_flush(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int y = 0; y < image_.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image_.width; ++x) {
      const std::uint32_t p = row[x];
      const std::uint32_t a = p >> 24;
      const auto un = [&](std::uint32_t v) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (v * 255 + a / 2) / a));
      };
      image_.Set(x, y, {un((p >> 16) & 0xff), un((p >> 8) & 0xff), un(p & 0xff), static_cast<std::uint8_t>(a)});
    }
  }
  cairo_surface_destroy(surface_);
}

cairo_font_face_t* SansFontFace(bool bold) {
  const Fonts& f = LoadedFonts();
  return bold ? f.bold_face : f.regular_face;
}

void UseSans(cairo_t* cr, double size_px, bool bold) {
  cairo_set_font_face(cr, SansFontFace(bold));
  cairo_set_font_size(cr, size_px);
}

FontInfo PictureFont() {
  const Fonts& f = LoadedFonts();
  FontInfo info;
  FcChar8* s = nullptr;
  if (FcPatternGetString(f.regular, FC_FILE, 0, &s) == FcResultMatch) info.file = reinterpret_cast<const char*>(s);
  if (FcPatternGetString(f.regular, FC_FAMILY, 0, &s) == FcResultMatch) info.family = reinterpret_cast<const char*>(s);
  return info;
}

}  // namespace nudge::render

#pragma once
// The font of nudge's pictures and charts: "DejaVu Sans" (Debian's fonts-dejavu-core) as
// fontconfig resolves it, drawn with FreeType through Cairo.

#include <string>

namespace nudge::render {

/// The font file fontconfig gives for the pictures' font (e.g.
/// "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf") and its family name. Throws
/// std::runtime_error when fontconfig finds no font at all.
struct FontInfo {
  std::string file;
  std::string family;
};
FontInfo PictureFont();

}  // namespace nudge::render

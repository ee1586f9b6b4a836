#pragma once
// An 8-bit RGBA picture in memory, row 0 at the top, pixels row by row (width * 4 bytes a
// row, no padding), straight (not premultiplied) alpha. What the renderer returns, what
// the overlay and charts draw on, what WritePng writes.

#include <cassert>
#include <cstdint>
#include <vector>

namespace nudge::render {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba8&) const = default;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  Image() = default;
  /// A width x height image filled with `fill`.
  Image(int w, int h, Rgba8 fill = {});

  bool Empty() const { return width <= 0 || height <= 0; }
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Rgba8 At(int x, int y) const {
    assert(Contains(x, y));
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  void Set(int x, int y, Rgba8 c) {
    assert(Contains(x, y));
    std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
  }
};

}  // namespace nudge::render

#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/cairo_canvas.h"
#include "core/util/number_format.h"

namespace nudge::render {
namespace {

using Box = OverlayLayout::Box;

void SetColour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

double TextWidth(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

bool Overlaps(const Box& a, const Box& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

std::string LengthText(double v) { return FormatSignificant(v, 6); }

}  // namespace

double NiceLength(double value) {
  const double e = std::floor(std::log10(value));
  const double base = std::pow(10.0, e);
  double best = base, best_err = 1e300;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    const double err = std::abs(std::log(m * base / value));
    if (err < best_err) {
      best_err = err;
      best = m * base;
    }
  }
  return best;
}

OverlayLayout DrawOverlay(Image& image, const Overlay& overlay, const Camera& camera) {
  OverlayLayout layout;
  CairoCanvas canvas(image);
  cairo_t* cr = canvas.get();
  const double w = image.width, h = image.height;
  const double s = h / 1200.0;  // text scale
  const double font = 22.0 * s, pad = 6.0 * s;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

  // Title.
  if (!overlay.title.empty()) {
    UseSans(cr, 30.0 * s, true);
    SetColour(cr, Palette::kText);
    cairo_move_to(cr, 24.0 * s, 48.0 * s);
    cairo_show_text(cr, overlay.title.c_str());
  }
  if (!overlay.subtitle.empty()) {
    UseSans(cr, 20.0 * s);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.33);
    cairo_move_to(cr, 24.0 * s, 78.0 * s);
    cairo_show_text(cr, overlay.subtitle.c_str());
  }

  // Legend, bottom left.
  if (!overlay.legend.empty()) {
    UseSans(cr, 19.0 * s);
    const double row = 27.0 * s, swatch = 18.0 * s;
    double text_w = 0.0;
    for (const LegendEntry& e : overlay.legend) text_w = std::max(text_w, TextWidth(cr, e.text));
    Box box;
    box.w = swatch + 6 * pad + text_w;
    box.h = row * overlay.legend.size() + 2 * pad;
    box.x = 16.0 * s;
    box.y = h - 16.0 * s - box.h;
    cairo_rectangle(cr, box.x, box.y, box.w, box.h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.62);
    cairo_set_line_width(cr, 1.0 * s);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < overlay.legend.size(); ++i) {
      const LegendEntry& e = overlay.legend[i];
      const double y0 = box.y + pad + row * i + (row - swatch) / 2;
      const double x0 = box.x + 2 * pad;
      if (e.line) {
        cairo_move_to(cr, x0, y0 + swatch / 2);
        cairo_line_to(cr, x0 + swatch, y0 + swatch / 2);
        SetColour(cr, e.colour.WithAlpha(1.0));
        cairo_set_line_width(cr, 4.0 * s);
        cairo_stroke(cr);
      } else {
        // The colour over white, as a translucent part over the background.
        cairo_rectangle(cr, x0, y0, swatch, swatch);
        SetColour(cr, e.colour);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.38);
        cairo_set_line_width(cr, 1.0 * s);
        cairo_stroke(cr);
      }
      SetColour(cr, Palette::kText);
      cairo_move_to(cr, x0 + swatch + pad * 2, y0 + swatch * 0.8);
      cairo_show_text(cr, e.text.c_str());
    }
    layout.legend = box;
  }

  // Scale bar, bottom right.
  if (overlay.scale_bar) {
    const double ppu = camera.PixelsPerUnit(camera.target, image.height);
    const double length = NiceLength(w / 5.0 / ppu);
    const double px = length * ppu;
    const double x1 = w - 32.0 * s, x0 = x1 - px, y = h - 40.0 * s;
    SetColour(cr, Palette::kText);
    cairo_set_line_width(cr, 4.0 * s);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 2.0 * s);
    for (double x : {x0, x1}) {
      cairo_move_to(cr, x, y - 10.0 * s);
      cairo_line_to(cr, x, y + 10.0 * s);
    }
    cairo_stroke(cr);
    UseSans(cr, 20.0 * s);
    std::string text = LengthText(length) + " " + overlay.units;
    if (camera.projection == Projection::kPerspective) text += " (at the centre)";
    const double tw = TextWidth(cr, text);
    cairo_move_to(cr, 0.5 * (x0 + x1) - tw / 2, y - 16.0 * s);
    cairo_show_text(cr, text.c_str());
    layout.scale_bar = {std::min(x0, 0.5 * (x0 + x1) - tw / 2), y - 40.0 * s, std::max(px, tw), 52.0 * s};
    layout.scale_bar_length = length;
    layout.scale_bar_pixels = px;
  }

  // Axis triad, above the scale bar: each world axis as the camera sees it, a short line
  // from a common origin (an axis pointing at or away from the viewer is a dot or ring).
  if (overlay.axes) {
    const double len = 46.0 * s, ox = w - 32.0 * s - 80.0 * s, oy = h - 100.0 * s - len;
    const Eigen::Vector3d right = camera.Right(), up = camera.TrueUp(), forward = camera.Forward();
    UseSans(cr, 17.0 * s, true);
    cairo_set_line_width(cr, 2.5 * s);
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i);
      const double dx = axis.dot(right) * len, dy = -axis.dot(up) * len;
      cairo_set_source_rgb(cr, 0.25, 0.25, 0.28);
      const double planar = std::hypot(dx, dy);
      if (planar > 0.2 * len) {
        cairo_move_to(cr, ox, oy);
        cairo_line_to(cr, ox + dx, oy + dy);
        cairo_stroke(cr);
        // Arrow head.
        const double ux = dx / planar, uy = dy / planar, hs = 7.0 * s;
        cairo_move_to(cr, ox + dx, oy + dy);
        cairo_line_to(cr, ox + dx - hs * ux - 0.6 * hs * uy, oy + dy - hs * uy + 0.6 * hs * ux);
        cairo_line_to(cr, ox + dx - hs * ux + 0.6 * hs * uy, oy + dy - hs * uy - 0.6 * hs * ux);
        cairo_close_path(cr);
        cairo_fill(cr);
      }
      const std::string text = std::string("+") + names[i];
      const double tw = TextWidth(cr, text);
      if (planar > 0.2 * len) {
        cairo_move_to(cr, ox + dx * 1.35 - tw / 2, oy + dy * 1.35 + 6.0 * s);
      } else {
        // Along the view: a ring at the origin, with a dot when the axis points at the
        // viewer and a cross when away; the name opposite the other two axes.
        cairo_new_path(cr);  // no line from where the last text ended
        cairo_arc(cr, ox, oy, 7.0 * s, 0, 2 * 3.14159265358979);
        cairo_stroke(cr);
        if (axis.dot(forward) < 0) {
          cairo_new_path(cr);
          cairo_arc(cr, ox, oy, 2.5 * s, 0, 2 * 3.14159265358979);
          cairo_fill(cr);
        } else {
          cairo_move_to(cr, ox - 5 * s, oy - 5 * s);
          cairo_line_to(cr, ox + 5 * s, oy + 5 * s);
          cairo_move_to(cr, ox + 5 * s, oy - 5 * s);
          cairo_line_to(cr, ox - 5 * s, oy + 5 * s);
          cairo_stroke(cr);
        }
        double mx = 0, my = 0;
        for (int j = 0; j < 3; ++j)
          if (j != i) {
            mx += Eigen::Vector3d::Unit(j).dot(right);
            my -= Eigen::Vector3d::Unit(j).dot(up);
          }
        const double m = std::hypot(mx, my);
        const double lx = m > 1e-9 ? -mx / m : -0.7, ly = m > 1e-9 ? -my / m : 0.7;
        cairo_move_to(cr, ox + lx * 24.0 * s - tw / 2, oy + ly * 24.0 * s + 6.0 * s);
      }
      cairo_show_text(cr, text.c_str());
    }
    layout.axes = {ox - len * 1.6, oy - len * 1.6, len * 3.2, len * 3.2};
  }

  // Labels.
  std::vector<Box> taken;
  if (layout.axes.w > 0) taken.push_back(layout.axes);
  if (!overlay.title.empty() || !overlay.subtitle.empty()) {
    UseSans(cr, 30.0 * s, true);
    double tw = TextWidth(cr, overlay.title);
    UseSans(cr, 20.0 * s);
    tw = std::max(tw, TextWidth(cr, overlay.subtitle));
    taken.push_back({0, 0, 24.0 * s + tw + 8.0 * s, (overlay.subtitle.empty() ? 60.0 : 90.0) * s});
  }
  if (layout.legend.w > 0) taken.push_back(layout.legend);
  for (const auto& group : overlay.keep_clear_W) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Eigen::Vector3d& p : group) {
      const Eigen::Vector3d q = camera.ToPixel(p, image.width, image.height);
      x0 = std::min(x0, q.x());
      y0 = std::min(y0, q.y());
      x1 = std::max(x1, q.x());
      y1 = std::max(y1, q.y());
    }
    if (x0 <= x1) taken.push_back({x0 - 12.0 * s, y0 - 12.0 * s, x1 - x0 + 24.0 * s, y1 - y0 + 24.0 * s});
  }
  if (layout.scale_bar.w > 0) taken.push_back(layout.scale_bar);
  for (const Label& label : overlay.labels) {
    const Eigen::Vector3d p = camera.ToPixel(label.anchor_W, image.width, image.height);
    UseSans(cr, font, true);
    double tw = TextWidth(cr, label.text);
    if (!label.detail.empty()) {
      UseSans(cr, font * 0.9);
      tw = std::max(tw, TextWidth(cr, label.detail));
    }
    Box box;
    box.w = tw + 2 * pad;
    box.h = (label.detail.empty() ? 1.0 : 2.0) * font * 1.25 + 2 * pad;
    const double r = 70.0 * s;
    const double angles[] = {-45, -135, 45, 135, -90, 90, 0, 180, -20, -160, 20, 160};
    bool placed = false;
    Box first;
    bool have_first = false;
    for (double a : angles) {
      for (double k : {1.0, 1.8, 2.6}) {
        const double t = a * 3.14159265358979 / 180.0;
        const double cx = p.x() + k * r * std::cos(t), cy = p.y() + k * r * std::sin(t);
        Box b = box;
        b.x = std::cos(t) >= -1e-9 ? cx : cx - box.w;
        b.y = cy - box.h / 2;
        if (b.x < 4 || b.y < 4 || b.x + b.w > w - 4 || b.y + b.h > h - 4) continue;
        if (!have_first) {
          first = b;
          have_first = true;
        }
        if (std::none_of(taken.begin(), taken.end(), [&](const Box& o) { return Overlaps(o, b); })) {
          box = b;
          placed = true;
          break;
        }
      }
      if (placed) break;
    }
    if (!placed) {
      if (!have_first) continue;  // no room at all: the picture is too small for the label
      box = first;
    }
    taken.push_back(box);
    layout.labels.push_back(box);
    // Leader line from the anchor to the nearest point of the box.
    const double lx = std::clamp(p.x(), box.x, box.x + box.w), ly = std::clamp(p.y(), box.y, box.y + box.h);
    SetColour(cr, label.colour.WithAlpha(1.0));
    cairo_set_line_width(cr, 2.0 * s);
    cairo_move_to(cr, p.x(), p.y());
    cairo_line_to(cr, lx, ly);
    cairo_stroke(cr);
    cairo_arc(cr, p.x(), p.y(), 4.5 * s, 0, 2 * 3.14159265358979);
    cairo_fill(cr);
    cairo_rectangle(cr, box.x, box.y, box.w, box.h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_fill_preserve(cr);
    SetColour(cr, label.colour.WithAlpha(1.0));
    cairo_set_line_width(cr, 1.5 * s);
    cairo_stroke(cr);
    SetColour(cr, Palette::kText);
    UseSans(cr, font, true);
    cairo_move_to(cr, box.x + pad, box.y + pad + font);
    cairo_show_text(cr, label.text.c_str());
    if (!label.detail.empty()) {
      UseSans(cr, font * 0.9);
      cairo_move_to(cr, box.x + pad, box.y + pad + font * 2.25);
      cairo_show_text(cr, label.detail.c_str());
    }
  }
  return layout;
}

}  // namespace nudge::render

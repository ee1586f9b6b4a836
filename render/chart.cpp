#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/cairo_canvas.h"

namespace nudge::render {
namespace {

// Tick step: a 1-2-5 number giving about `count` ticks over span.
double TickStep(double span, int count) {
  const double raw = span / count;
  const double e = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= raw) return m * e;
  return 10.0 * e;
}

std::string TickText(double v, double step) {
  char buffer[32];
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buffer;
}

void SetColour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

}  // namespace

Colour SeriesColour(std::size_t index) {
  static constexpr Colour kColours[] = {{0.95, 0.45, 0.0, 1}, {0.12, 0.35, 0.85, 1}, {0.1, 0.6, 0.25, 1},
                                        {0.55, 0.25, 0.7, 1}, {0.8, 0.1, 0.15, 1},  {0.35, 0.35, 0.35, 1},
                                        {0.0, 0.6, 0.65, 1},  {0.7, 0.55, 0.0, 1}};
  return kColours[index % (sizeof kColours / sizeof kColours[0])];
}

Image RenderChart(const ChartSpec& spec, ChartLayout* layout_out) {
  if (spec.width < 200 || spec.height < 200 || spec.width > 8000 || spec.height > 8000)
    throw std::invalid_argument("chart size outside 200..8000");
  double x_min = 1e300, x_max = -1e300, y_min = 0.0, y_max = -1e300;
  for (const ChartSeries& s : spec.series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("chart series " + s.name + ": x and y differ in length");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        throw std::invalid_argument("chart series " + s.name + ": non-finite value");
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
      y_min = std::min(y_min, s.y[i]);
      y_max = std::max(y_max, s.y[i]);
    }
  }
  if (x_min > x_max) x_min = 0, x_max = 1;
  if (x_max - x_min <= 0) x_max = x_min + 1;
  if (y_max <= y_min) y_max = y_min + 1;
  y_max += 0.08 * (y_max - y_min);  // room above the highest line
  const double x_step = TickStep(x_max - x_min, 8), y_step = TickStep(y_max - y_min, 6);
  y_max = std::ceil(y_max / y_step - 1e-9) * y_step;
  y_min = std::floor(y_min / y_step + 1e-9) * y_step;

  Image image(spec.width, spec.height, {255, 255, 255, 255});
  ChartLayout layout;
  {
    CairoCanvas canvas(image);
    cairo_t* cr = canvas.get();
    const double s = spec.height / 700.0;
    const double left = 95 * s, right = 30 * s, top = 70 * s, bottom = 80 * s;
    layout.plot_x = left;
    layout.plot_y = top;
    layout.plot_w = spec.width - left - right;
    layout.plot_h = spec.height - top - bottom;
    layout.x_min = x_min, layout.x_max = x_max, layout.y_min = y_min, layout.y_max = y_max;
    const auto px = [&](double x) { return left + (x - x_min) / (x_max - x_min) * layout.plot_w; };
    const auto py = [&](double y) { return top + (1.0 - (y - y_min) / (y_max - y_min)) * layout.plot_h; };

    UseSans(cr, 24 * s, true);
    SetColour(cr, Palette::kText);
    cairo_move_to(cr, left, 40 * s);
    cairo_show_text(cr, spec.title.c_str());

    // Grid and ticks.
    UseSans(cr, 16 * s);
    cairo_set_line_width(cr, 1.0 * s);
    for (double y = y_min; y <= y_max + 1e-9 * y_step; y += y_step) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.9);
      cairo_move_to(cr, left, py(y));
      cairo_line_to(cr, left + layout.plot_w, py(y));
      cairo_stroke(cr);
      const std::string t = TickText(y, y_step);
      cairo_text_extents_t e;
      cairo_text_extents(cr, t.c_str(), &e);
      SetColour(cr, Palette::kText);
      cairo_move_to(cr, left - 10 * s - e.x_advance, py(y) + 6 * s);
      cairo_show_text(cr, t.c_str());
    }
    const double x_first = std::ceil(x_min / x_step - 1e-9) * x_step;
    for (double x = x_first; x <= x_max + 1e-9 * x_step; x += x_step) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.9);
      cairo_move_to(cr, px(x), top);
      cairo_line_to(cr, px(x), top + layout.plot_h);
      cairo_stroke(cr);
      const std::string t = TickText(x, x_step);
      cairo_text_extents_t e;
      cairo_text_extents(cr, t.c_str(), &e);
      SetColour(cr, Palette::kText);
      cairo_move_to(cr, px(x) - e.x_advance / 2, top + layout.plot_h + 24 * s);
      cairo_show_text(cr, t.c_str());
    }
    SetColour(cr, Palette::kText);
    cairo_set_line_width(cr, 1.5 * s);
    cairo_rectangle(cr, left, top, layout.plot_w, layout.plot_h);
    cairo_stroke(cr);

    UseSans(cr, 18 * s);
    cairo_text_extents_t e;
    cairo_text_extents(cr, spec.x_label.c_str(), &e);
    cairo_move_to(cr, left + layout.plot_w / 2 - e.x_advance / 2, spec.height - 20 * s);
    cairo_show_text(cr, spec.x_label.c_str());
    cairo_save(cr);
    cairo_text_extents(cr, spec.y_label.c_str(), &e);
    cairo_move_to(cr, 28 * s, top + layout.plot_h / 2 + e.x_advance / 2);
    cairo_rotate(cr, -3.14159265358979 / 2);
    cairo_show_text(cr, spec.y_label.c_str());
    cairo_restore(cr);

    // Series, clipped to the plot.
    cairo_save(cr);
    cairo_rectangle(cr, left, top, layout.plot_w, layout.plot_h);
    cairo_clip(cr);
    for (const ChartSeries& series : spec.series) {
      if (series.x.empty()) continue;
      SetColour(cr, series.colour);
      cairo_set_line_width(cr, 3.0 * s);
      const double dash[] = {10 * s, 6 * s};
      cairo_set_dash(cr, dash, series.dashed ? 2 : 0, 0);
      cairo_move_to(cr, px(series.x[0]), py(series.y[0]));
      for (std::size_t i = 1; i < series.x.size(); ++i) {
        if (series.steps) cairo_line_to(cr, px(series.x[i - 1]), py(series.y[i]));
        cairo_line_to(cr, px(series.x[i]), py(series.y[i]));
      }
      cairo_stroke(cr);
      cairo_set_dash(cr, dash, 0, 0);
      if (series.x.size() <= 60)
        for (std::size_t i = 0; i < series.x.size(); ++i) {
          cairo_arc(cr, px(series.x[i]), py(series.y[i]), 4 * s, 0, 2 * 3.14159265358979);
          cairo_fill(cr);
        }
    }
    cairo_restore(cr);

    // Legend, top right inside the plot.
    if (!spec.series.empty()) {
      UseSans(cr, 16 * s);
      double w = 0;
      for (const ChartSeries& series : spec.series) {
        cairo_text_extents(cr, series.name.c_str(), &e);
        w = std::max(w, e.x_advance);
      }
      const double row = 24 * s, bw = w + 60 * s, bh = row * spec.series.size() + 12 * s;
      const double bx = left + layout.plot_w - bw - 10 * s, by = top + 10 * s;
      cairo_rectangle(cr, bx, by, bw, bh);
      cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.62);
      cairo_set_line_width(cr, 1.0 * s);
      cairo_stroke(cr);
      for (std::size_t i = 0; i < spec.series.size(); ++i) {
        const ChartSeries& series = spec.series[i];
        const double y = by + 6 * s + row * (i + 0.5);
        SetColour(cr, series.colour);
        cairo_set_line_width(cr, 3.0 * s);
        const double dash[] = {10 * s, 6 * s};
        cairo_set_dash(cr, dash, series.dashed ? 2 : 0, 0);
        cairo_move_to(cr, bx + 10 * s, y);
        cairo_line_to(cr, bx + 40 * s, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, dash, 0, 0);
        SetColour(cr, Palette::kText);
        cairo_move_to(cr, bx + 48 * s, y + 6 * s);
        cairo_show_text(cr, series.name.c_str());
      }
    }
  }
  if (layout_out) *layout_out = layout;
  return image;
}

std::vector<double> TravelledDistance(const Path& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    s[i] = s[i - 1] + (path[i].robot.position - path[i - 1].robot.position).norm();
  return s;
}

ChartSpec DisplacementChart(const Scene& scene, const Path& path, ObstacleInterpolation interpolation) {
  ChartSpec spec;
  const std::string u = UnitsName(scene.units);
  spec.title = "Displacement of the active parts along the path";
  spec.x_label = "distance travelled by the robot's reference point (" + u + ")";
  spec.y_label = "displacement (" + u + ")";
  const std::vector<double> x = TravelledDistance(path);
  const auto active = scene.ActivePartIndices();
  for (std::size_t q = 0; q < active.size(); ++q) {
    ChartSeries s;
    s.name = scene.parts[active[q]].name;
    s.colour = SeriesColour(q);
    s.x = x;
    s.steps = interpolation == ObstacleInterpolation::kTeleport;
    for (const Configuration& c : path) s.y.push_back(q < c.offsets.size() ? c.offsets[q].norm() : 0.0);
    spec.series.push_back(std::move(s));
  }
  return spec;
}

ChartSpec PenetrationChart(const PenetrationSeries& series, Units units) {
  ChartSpec spec;
  const std::string u = UnitsName(units);
  spec.title = series.part + ": penetration depth, used displacement and play";
  spec.x_label = "distance travelled by the robot's reference point (" + u + ")";
  spec.y_label = "length (" + u + ")";
  spec.series.push_back({"penetration depth", SeriesColour(4), series.x, series.depth, false, false});
  spec.series.push_back({"used displacement", SeriesColour(0), series.x, series.used_displacement, false, false});
  ChartSeries play{"play", SeriesColour(5), {}, {}, false, true};
  if (!series.x.empty()) {
    play.x = {series.x.front(), series.x.back()};
    play.y = {series.play, series.play};
  }
  spec.series.push_back(play);
  return spec;
}

}  // namespace nudge::render

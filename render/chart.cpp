#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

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

// The ranges of a chart's axes and their tick steps, from its data: y from 0 at most, 8%
// room above the highest line, both ends of y on a tick. Throws std::invalid_argument on a
// series or band whose arrays differ in length or hold a non-finite value.
struct AxisRanges {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double x_step = 0, y_step = 0;
};

AxisRanges RangesOf(const ChartSpec& spec) {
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
  for (const ChartBand& b : spec.bands) {
    if (b.x.size() != b.lower.size() || b.x.size() != b.upper.size())
      throw std::invalid_argument("chart band " + b.name + ": x, lower and upper differ in length");
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      if (!std::isfinite(b.x[i]) || !std::isfinite(b.lower[i]) || !std::isfinite(b.upper[i]))
        throw std::invalid_argument("chart band " + b.name + ": non-finite value");
      x_min = std::min(x_min, b.x[i]);
      x_max = std::max(x_max, b.x[i]);
      y_min = std::min(y_min, b.lower[i]);
      y_max = std::max(y_max, b.upper[i]);
    }
  }
  if (x_min > x_max) x_min = 0, x_max = 1;
  if (x_max - x_min <= 0) x_max = x_min + 1;
  if (y_max <= y_min) y_max = y_min + 1;
  y_max += 0.08 * (y_max - y_min);  // room above the highest line
  const double x_step = TickStep(x_max - x_min, 8), y_step = TickStep(y_max - y_min, 6);
  y_max = std::ceil(y_max / y_step - 1e-9) * y_step;
  y_min = std::floor(y_min / y_step + 1e-9) * y_step;
  return {x_min, x_max, y_min, y_max, x_step, y_step};
}

// An entry of the legend strip, at its place: x from the strip's left, its row.
struct StripEntry {
  std::string name;
  Colour colour;
  bool band = false, dashed = false;
  double x = 0;
  int row = 0;
};

// The legend's entries (bands first), laid out left to right and wrapped to `room` pixels.
std::vector<StripEntry> LayOutStrip(cairo_t* cr, const ChartSpec& spec, double room, double s) {
  std::vector<StripEntry> entries;
  for (const ChartBand& b : spec.bands) entries.push_back({b.name, b.colour, true, false});
  for (const ChartSeries& series : spec.series) entries.push_back({series.name, series.colour, false, series.dashed});
  UseSans(cr, 16 * s);
  double x = 0;
  int row = 0;
  for (StripEntry& en : entries) {
    cairo_text_extents_t te;
    cairo_text_extents(cr, en.name.c_str(), &te);
    const double w = 38 * s + te.x_advance + 28 * s;
    if (x > 0 && x + w > room) {
      x = 0;
      ++row;
    }
    en.x = x;
    en.row = row;
    x += w;
  }
  return entries;
}

// The plot's frame on the image and the data's ranges: where a value is drawn.
struct PlotFrame {
  const ChartLayout& layout;
  double X(double x) const {
    return layout.plot_x + (x - layout.x_min) / (layout.x_max - layout.x_min) * layout.plot_w;
  }
  double Y(double y) const {
    return layout.plot_y + (1.0 - (y - layout.y_min) / (layout.y_max - layout.y_min)) * layout.plot_h;
  }
};

void DrawGrid(cairo_t* cr, const PlotFrame& plot, const AxisRanges& r, double s) {
  const ChartLayout& l = plot.layout;
  const double left = l.plot_x, top = l.plot_y;
  UseSans(cr, 16 * s);
  cairo_set_line_width(cr, 1.0 * s);
  for (double y = r.y_min; y <= r.y_max + 1e-9 * r.y_step; y += r.y_step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.9);
    cairo_move_to(cr, left, plot.Y(y));
    cairo_line_to(cr, left + l.plot_w, plot.Y(y));
    cairo_stroke(cr);
    const std::string t = TickText(y, r.y_step);
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    SetColour(cr, Palette::kText);
    cairo_move_to(cr, left - 10 * s - e.x_advance, plot.Y(y) + 6 * s);
    cairo_show_text(cr, t.c_str());
  }
  const double x_first = std::ceil(r.x_min / r.x_step - 1e-9) * r.x_step;
  for (double x = x_first; x <= r.x_max + 1e-9 * r.x_step; x += r.x_step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.9);
    cairo_move_to(cr, plot.X(x), top);
    cairo_line_to(cr, plot.X(x), top + l.plot_h);
    cairo_stroke(cr);
    const std::string t = TickText(x, r.x_step);
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    SetColour(cr, Palette::kText);
    cairo_move_to(cr, plot.X(x) - e.x_advance / 2, top + l.plot_h + 24 * s);
    cairo_show_text(cr, t.c_str());
  }
  SetColour(cr, Palette::kText);
  cairo_set_line_width(cr, 1.5 * s);
  cairo_rectangle(cr, left, top, l.plot_w, l.plot_h);
  cairo_stroke(cr);
}

void DrawAxisLabels(cairo_t* cr, const ChartSpec& spec, const ChartLayout& l, double s) {
  UseSans(cr, 18 * s);
  cairo_text_extents_t e;
  cairo_text_extents(cr, spec.x_label.c_str(), &e);
  cairo_move_to(cr, l.plot_x + l.plot_w / 2 - e.x_advance / 2, spec.height - 20 * s);
  cairo_show_text(cr, spec.x_label.c_str());
  cairo_save(cr);
  cairo_text_extents(cr, spec.y_label.c_str(), &e);
  cairo_move_to(cr, 28 * s, l.plot_y + l.plot_h / 2 + e.x_advance / 2);
  cairo_rotate(cr, -3.14159265358979 / 2);
  cairo_show_text(cr, spec.y_label.c_str());
  cairo_restore(cr);
}

// The bands, then the series (dots on the points of a series of 60 at most), clipped to
// the plot.
void DrawData(cairo_t* cr, const ChartSpec& spec, const PlotFrame& plot, double s) {
  const ChartLayout& l = plot.layout;
  cairo_save(cr);
  cairo_rectangle(cr, l.plot_x, l.plot_y, l.plot_w, l.plot_h);
  cairo_clip(cr);
  for (const ChartBand& band : spec.bands) {
    if (band.x.empty()) continue;
    cairo_move_to(cr, plot.X(band.x[0]), plot.Y(band.upper[0]));
    for (std::size_t i = 1; i < band.x.size(); ++i) cairo_line_to(cr, plot.X(band.x[i]), plot.Y(band.upper[i]));
    for (std::size_t i = band.x.size(); i-- > 0;) cairo_line_to(cr, plot.X(band.x[i]), plot.Y(band.lower[i]));
    cairo_close_path(cr);
    SetColour(cr, band.colour);
    cairo_fill(cr);
  }
  for (const ChartSeries& series : spec.series) {
    if (series.x.empty()) continue;
    SetColour(cr, series.colour);
    cairo_set_line_width(cr, 3.0 * s);
    const double dash[] = {10 * s, 6 * s};
    cairo_set_dash(cr, dash, series.dashed ? 2 : 0, 0);
    cairo_move_to(cr, plot.X(series.x[0]), plot.Y(series.y[0]));
    for (std::size_t i = 1; i < series.x.size(); ++i) {
      if (series.steps) cairo_line_to(cr, plot.X(series.x[i - 1]), plot.Y(series.y[i]));
      cairo_line_to(cr, plot.X(series.x[i]), plot.Y(series.y[i]));
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    if (series.x.size() <= 60)
      for (std::size_t i = 0; i < series.x.size(); ++i) {
        cairo_arc(cr, plot.X(series.x[i]), plot.Y(series.y[i]), 4 * s, 0, 2 * 3.14159265358979);
        cairo_fill(cr);
      }
  }
  cairo_restore(cr);
}

// The legend: a strip between the title and the plot, so it never covers a curve.
void DrawStrip(cairo_t* cr, const std::vector<StripEntry>& entries, double left, double s) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const StripEntry& en = entries[i];
    const double x0 = left + en.x, y = 40 * s + 30 * s + en.row * 26 * s;
    if (en.band) {
      cairo_rectangle(cr, x0, y - 7 * s, 30 * s, 14 * s);
      SetColour(cr, en.colour);
      cairo_fill(cr);
    } else {
      SetColour(cr, en.colour);
      cairo_set_line_width(cr, 3.0 * s);
      const double dash[] = {10 * s, 6 * s};
      cairo_set_dash(cr, dash, en.dashed ? 2 : 0, 0);
      cairo_move_to(cr, x0, y);
      cairo_line_to(cr, x0 + 30 * s, y);
      cairo_stroke(cr);
      cairo_set_dash(cr, dash, 0, 0);
    }
    SetColour(cr, Palette::kText);
    UseSans(cr, 16 * s);
    cairo_move_to(cr, x0 + 38 * s, y + 6 * s);
    cairo_show_text(cr, en.name.c_str());
  }
}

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
  const AxisRanges r = RangesOf(spec);
  Image image(spec.width, spec.height, {255, 255, 255, 255});
  ChartLayout layout;
  {
    CairoCanvas canvas(image);
    cairo_t* cr = canvas.get();
    const double s = spec.height / 700.0;
    // The legend laid out first: the strip's height sets the plot's top.
    const double left = 95 * s, right = 30 * s, bottom = 80 * s;
    const std::vector<StripEntry> entries = LayOutStrip(cr, spec, spec.width - left - right, s);
    const int legend_rows = entries.empty() ? 0 : entries.back().row + 1;
    const double top = 70 * s + legend_rows * 26 * s;
    layout.plot_x = left;
    layout.plot_y = top;
    layout.plot_w = spec.width - left - right;
    layout.plot_h = spec.height - top - bottom;
    layout.x_min = r.x_min, layout.x_max = r.x_max, layout.y_min = r.y_min, layout.y_max = r.y_max;
    const PlotFrame plot{layout};

    UseSans(cr, 24 * s, true);
    SetColour(cr, Palette::kText);
    cairo_move_to(cr, left, 40 * s);
    cairo_show_text(cr, spec.title.c_str());
    DrawGrid(cr, plot, r, s);
    DrawAxisLabels(cr, spec, layout, s);
    DrawData(cr, spec, plot, s);
    DrawStrip(cr, entries, left, s);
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

PenetrationSeries SeriesFromProfile(const PartPenetration& part, const Path& path) {
  PenetrationSeries out;
  out.part = part.name;
  out.play = part.play;
  const std::vector<double> s = TravelledDistance(path);
  for (const DepthSample& d : part.profile) {
    double x = 0.0;
    if (!s.empty()) {
      const double at = std::clamp(d.at, 0.0, static_cast<double>(s.size() - 1));
      const std::size_t i = std::min(static_cast<std::size_t>(at), s.size() - 1);
      const double t = at - static_cast<double>(i);
      x = i + 1 < s.size() ? s[i] + t * (s[i + 1] - s[i]) : s[i];
    }
    out.x.push_back(x);
    out.depth_lower.push_back(d.lower);
    out.depth_upper.push_back(d.upper);
    out.used_displacement.push_back(d.used);
  }
  return out;
}

ChartSpec PenetrationChart(const PenetrationSeries& series, Units units) {
  ChartSpec spec;
  const std::string u = UnitsName(units);
  spec.title = series.part + ": penetration depth at its own pose, used displacement and play";
  spec.x_label = "distance travelled by the robot's reference point (" + u + ")";
  spec.y_label = "length (" + u + ")";
  bool closed = series.depth_lower.size() == series.depth_upper.size();
  for (std::size_t i = 0; closed && i < series.depth_lower.size(); ++i)
    closed = series.depth_upper[i] - series.depth_lower[i] <= 1e-12 * (1.0 + std::abs(series.depth_upper[i]));
  const Colour depth = SeriesColour(4);
  if (closed) {
    spec.series.push_back({"penetration depth", depth, series.x, series.depth_upper, false, false});
  } else {
    spec.bands.push_back({"penetration depth (between its bounds)", depth.WithAlpha(0.25), series.x,
                          series.depth_lower, series.depth_upper});
    spec.series.push_back({"depth, upper bound", depth, series.x, series.depth_upper, false, false});
    spec.series.push_back({"depth, lower bound", depth.WithAlpha(0.7), series.x, series.depth_lower, false, true});
  }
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

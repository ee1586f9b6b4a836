#pragma once
// Line charts drawn with Cairo (render/font.h's font): the displacement of each active
// part along a path, and, once the penetration-depth post-pass of issue 5 produces them,
// penetration depth, used displacement and play along the path of one part. The chart
// functions take plain series, so they do not depend on where the numbers come from.

#include <string>
#include <vector>

#include "core/analysis/penetration_analysis.h"
#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "render/colour.h"
#include "render/image.h"

namespace nudge::render {

struct ChartSeries {
  std::string name;
  Colour colour;
  std::vector<double> x;  ///< increasing
  std::vector<double> y;  ///< same length as x
  /// Step series: y[i] holds on (x[i - 1], x[i]] (a teleporting part takes a segment's
  /// end offset for the whole segment); otherwise straight lines between the points.
  bool steps = false;
  bool dashed = false;
};

/// A filled band between two curves over the same x (a bracket [lower, upper]).
struct ChartBand {
  std::string name;
  Colour colour;  ///< the fill; drawn translucent (colour.a is used as given)
  std::vector<double> x;  ///< increasing
  std::vector<double> lower;
  std::vector<double> upper;  ///< >= lower, same length as x
};

struct ChartSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<ChartBand> bands;  ///< drawn under the series
  std::vector<ChartSeries> series;
  int width = 1200;
  int height = 700;
};

/// Where RenderChart put the plot area (pixels), for tests.
struct ChartLayout {
  double plot_x = 0, plot_y = 0, plot_w = 0, plot_h = 0;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< the axes' ranges
};

/// White background, axes with 1-2-5 ticks (y from 0 or below), the bands, the series, the
/// title at the top and under it a legend strip (bands, then series) above the plot. A chart with
/// no points shows empty axes. Throws std::invalid_argument on a series or band whose
/// vectors differ in length, a non-finite value, or a size outside [200, 8000].
Image RenderChart(const ChartSpec& spec, ChartLayout* layout = nullptr);

/// The colours of successive series (orange, blue, green, purple, ...).
Colour SeriesColour(std::size_t index);

/// The displacement |offset| of each active part along `path`, against the distance the
/// robot's reference point has travelled (scene units); steps with teleportation.
ChartSpec DisplacementChart(const Scene& scene, const Path& path, ObstacleInterpolation interpolation);

/// What the penetration-depth post-pass gives for one active part along the path.
struct PenetrationSeries {
  std::string part;
  std::vector<double> x;                  ///< distance travelled by the reference point
  std::vector<double> depth_lower;        ///< penetration depth without displacement: the
  std::vector<double> depth_upper;        ///< bracket [lower, upper] at each sample
  std::vector<double> used_displacement;  ///< |offset| the path uses there
  double play = 0.0;
};

/// The series of one part's PartPenetration::profile (core/analysis/penetration_analysis.h) along
/// `path`: each sample's path position `at` (segment + t) mapped to the distance the
/// robot's reference point has travelled there (linear within a segment).
PenetrationSeries SeriesFromProfile(const PartPenetration& part, const Path& path);

/// Depth, used displacement and play (a dashed constant) on one chart. Where the depth's
/// bracket is not closed (lower < upper somewhere) it is drawn as a band between the
/// bounds with both bounds as lines; otherwise as one line.
ChartSpec PenetrationChart(const PenetrationSeries& series, Units units);

/// Cumulative distance of the reference point over the path's configurations (0 first).
std::vector<double> TravelledDistance(const Path& path);

}  // namespace nudge::render

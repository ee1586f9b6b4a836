#include "tools/nudge/study_charts.h"

#include <algorithm>
#include <numeric>

#include "render/chart.h"
#include "render/png.h"

namespace nudge::cli {
namespace {

using render::ChartSeries;
using render::ChartSpec;

/// Play indices in increasing play order.
std::vector<std::size_t> PlayOrder(const StudySpec& spec) {
  std::vector<std::size_t> order(spec.grid.plays.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return spec.grid.plays[a] < spec.grid.plays[b]; });
  return order;
}

template <typename Value, typename Keep>
ChartSeries Series(const StudySpec& spec, const StudySummary& summary, std::size_t variant, const std::string& name,
                   std::size_t colour, bool dashed, Keep keep, Value value) {
  ChartSeries s;
  s.name = name;
  s.colour = render::SeriesColour(colour);
  s.dashed = dashed;
  const std::size_t V = spec.grid.variants.size();
  for (const std::size_t p : PlayOrder(spec)) {
    const CellStats& c = summary.Cell(p, variant, V);
    if (!keep(c)) continue;
    s.x.push_back(spec.grid.plays[p]);
    s.y.push_back(value(c));
  }
  return s;
}

}  // namespace

std::vector<std::string> WriteStudyCharts(const StudySpec& spec, const StudySummary& summary,
                                          const std::filesystem::path& dir) {
  const std::string u = spec.units;
  const std::size_t V = spec.grid.variants.size();
  auto has_trials = [](const CellStats& c) { return c.trials > 0; };
  auto has_solved = [](const CellStats& c) { return c.max_used_displacement.n > 0; };
  auto has_depth = [](const CellStats& c) { return c.max_pd_upper.n > 0; };

  ChartSpec time;
  time.title = spec.scene_name + ": search time against play (median; quartiles dashed)";
  time.x_label = "play (" + u + ")";
  time.y_label = "time (s)";
  ChartSpec success;
  success.title = spec.scene_name + ": success rate against play";
  success.x_label = time.x_label;
  success.y_label = "solved trials (fraction)";
  ChartSpec depth;
  depth.title = spec.scene_name + ": used displacement (solid) and penetration depth upper bound (dashed)";
  depth.x_label = time.x_label;
  depth.y_label = "largest over the active parts, mean of solved trials (" + u + ")";

  for (std::size_t v = 0; v < V; ++v) {
    const std::string& name = spec.grid.variants[v];
    time.series.push_back(Series(spec, summary, v, name + " median", v, false, has_trials,
                                 [](const CellStats& c) { return c.time_s.median; }));
    time.series.push_back(Series(spec, summary, v, name + " q25", v, true, has_trials,
                                 [](const CellStats& c) { return c.time_s.q25; }));
    time.series.push_back(Series(spec, summary, v, name + " q75", v, true, has_trials,
                                 [](const CellStats& c) { return c.time_s.q75; }));
    success.series.push_back(Series(spec, summary, v, name, v, false, has_trials,
                                    [](const CellStats& c) { return c.success_rate; }));
    depth.series.push_back(Series(spec, summary, v, name + " used", v, false, has_solved,
                                  [](const CellStats& c) { return c.max_used_displacement.mean; }));
    depth.series.push_back(Series(spec, summary, v, name + " depth", v, true, has_depth,
                                  [](const CellStats& c) { return c.max_pd_upper.mean; }));
  }
  ChartSeries play;
  play.name = "play";
  play.colour = render::Colour{0.55, 0.55, 0.58, 1.0};
  play.dashed = true;
  for (const std::size_t p : PlayOrder(spec)) {
    play.x.push_back(spec.grid.plays[p]);
    play.y.push_back(spec.grid.plays[p]);
  }
  depth.series.push_back(std::move(play));

  render::WritePng(dir / "time_vs_play.png", render::RenderChart(time));
  render::WritePng(dir / "success_vs_play.png", render::RenderChart(success));
  render::WritePng(dir / "depth_vs_play.png", render::RenderChart(depth));
  return {"time_vs_play.png", "success_vs_play.png", "depth_vs_play.png"};
}

}  // namespace nudge::cli

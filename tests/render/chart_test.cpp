#include "render/chart.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

TEST(RenderChart, DrawsASeriesWhereItsValuesAre) {
  ChartSpec spec;
  spec.title = "constant";
  spec.x_label = "x";
  spec.y_label = "y";
  spec.series.push_back({"one", {0.0, 0.0, 1.0, 1.0}, {0, 10}, {2, 2}, false, false});
  ChartLayout layout;
  const Image image = RenderChart(spec, &layout);
  EXPECT_EQ(image.width, 1200);
  EXPECT_EQ(image.height, 700);
  ASSERT_GT(layout.y_max, 2.0);
  EXPECT_EQ(layout.y_min, 0.0);
  // The line y = 2 at a third of the plot's width is pure blue.
  const double x = layout.plot_x + layout.plot_w / 3;
  const double y = layout.plot_y + (1 - (2.0 - layout.y_min) / (layout.y_max - layout.y_min)) * layout.plot_h;
  const Rgba8 c = image.At(static_cast<int>(x), static_cast<int>(y));
  EXPECT_LT(c.r, 60);
  EXPECT_GT(c.b, 200);
}

TEST(DisplacementChart, StepsOfTheTabAlongTheWitnessPath) {
  const Scene scene = test::SlotTab();
  const Path path = test::SlotTabPath();
  const ChartSpec spec = DisplacementChart(scene, path, ObstacleInterpolation::kTeleport);
  ASSERT_EQ(spec.series.size(), 1u);
  EXPECT_EQ(spec.series[0].name, "tab");
  EXPECT_TRUE(spec.series[0].steps);
  // Reference point: 0.4 over, 120 up, 0.4 back.
  const std::vector<double> x = {0, 0.4, 120.4, 120.8};
  ASSERT_EQ(spec.series[0].x.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(spec.series[0].x[i], x[i], 1e-9);
  EXPECT_NEAR(spec.series[0].y[1], 1.7, 1e-12);
  EXPECT_NEAR(spec.series[0].y[3], 0.0, 1e-12);
  const Image image = RenderChart(spec);
  test::SaveForInspection(image, "slot_tab_displacement_chart.png");
}

TEST(PenetrationChart, ExactDepthIsOneLineWithUsedDisplacementAndPlay) {
  PenetrationSeries s;
  s.part = "tab";
  s.x = {0, 1, 2, 3};
  s.depth_lower = s.depth_upper = {0, 2.5, 2.5, 0};
  s.used_displacement = {0, 1.6, 1.6, 0};
  s.play = 3;
  const ChartSpec spec = PenetrationChart(s, Units::kMillimetre);
  EXPECT_TRUE(spec.bands.empty());
  ASSERT_EQ(spec.series.size(), 3u);
  EXPECT_EQ(spec.series[0].name, "penetration depth");
  EXPECT_TRUE(spec.series[2].dashed);
  EXPECT_EQ(spec.series[2].y, (std::vector<double>{3, 3}));
  const Image image = RenderChart(spec);
  test::SaveForInspection(image, "penetration_chart.png");
  EXPECT_EQ(image.width, 1200);
}

// A hand-made profile over a hand-made path: the robot's reference point moves 10 along x
// on segment 0 and 30 along z on segment 1; the depth bracket is [1, 2] in the middle of
// segment 1 (at = 1.5, x = 10 + 15 = 25), the used displacement 2.5 from there on.
PartPenetration HandProfile() {
  PartPenetration p;
  p.name = "pin";
  p.part_index = 1;
  p.play = 3;
  p.exact = false;
  p.profile = {{0.0, 0, 0, 0}, {0.5, 0, 0, 0}, {1.0, 0, 0, 0}, {1.5, 1.0, 2.0, 2.5}, {2.0, 0, 0, 2.5}};
  return p;
}

Path HandPath() {
  Path path(3);
  path[0].robot.position = {0, 0, 0};
  path[1].robot.position = {10, 0, 0};
  path[2].robot.position = {10, 0, 30};
  return path;
}

TEST(SeriesFromProfile, MapsPathPositionsToTravelledDistance) {
  const PenetrationSeries s = SeriesFromProfile(HandProfile(), HandPath());
  EXPECT_EQ(s.part, "pin");
  EXPECT_EQ(s.play, 3.0);
  EXPECT_EQ(s.x, (std::vector<double>{0, 5, 10, 25, 40}));
  EXPECT_EQ(s.depth_lower, (std::vector<double>{0, 0, 0, 1, 0}));
  EXPECT_EQ(s.depth_upper, (std::vector<double>{0, 0, 0, 2, 0}));
  EXPECT_EQ(s.used_displacement, (std::vector<double>{0, 0, 0, 2.5, 2.5}));
}

TEST(PenetrationChart, BandBetweenTheBoundsAndCurvesWhereTheDataSay) {
  const ChartSpec spec = PenetrationChart(SeriesFromProfile(HandProfile(), HandPath()), Units::kMillimetre);
  ASSERT_EQ(spec.bands.size(), 1u);
  ASSERT_EQ(spec.series.size(), 4u);  // upper, lower, used, play
  ChartLayout l;
  const Image image = RenderChart(spec, &l);
  test::SaveForInspection(image, "penetration_band_chart.png");
  const auto px = [&](double x) { return static_cast<int>(l.plot_x + (x - l.x_min) / (l.x_max - l.x_min) * l.plot_w); };
  const auto py = [&](double y) {
    return static_cast<int>(l.plot_y + (1 - (y - l.y_min) / (l.y_max - l.y_min)) * l.plot_h);
  };
  EXPECT_EQ(l.x_min, 0.0);
  EXPECT_GE(l.x_max, 40.0);
  EXPECT_GE(l.y_max, 3.0);  // the play fits
  // At x = 24 the band lies between y = 0.93 and 1.87 (linear from x = 10 to 25): its
  // fill (pale red) at y = 1.4, white at y = 0.6 below it (the used displacement is at
  // 2.33 there; 1.4 and 0.6 are off the grid lines).
  const Rgba8 in_band = image.At(px(24), py(1.4));
  EXPECT_GT(in_band.r, 200);
  EXPECT_LT(in_band.g, 220);
  EXPECT_LT(in_band.g + 20, in_band.r);
  const Rgba8 below = image.At(px(24), py(0.6));
  EXPECT_EQ(below.r + below.g + below.b, 3 * 255) << int(below.r) << " " << int(below.g) << " " << int(below.b);
  // The used displacement (orange) at y = 2.5 on (25, 40]; the play (grey, dashed) at 3
  // somewhere between x = 30 and 35.
  const Rgba8 used = image.At(px(32), py(2.5));
  EXPECT_GT(used.r, 200);
  EXPECT_GT(used.g, 80);
  EXPECT_LT(used.b, 60);
  int grey = 0;
  for (int x = px(30); x < px(35); ++x) {
    const Rgba8 c = image.At(x, py(3.0));
    if (c.r < 120 && std::abs(c.r - c.g) < 12 && std::abs(c.g - c.b) < 12) ++grey;
  }
  EXPECT_GT(grey, 5);
  // Nothing drawn at y = 2.75 at x = 7 (every curve is at 0 there, the play at 3).
  const Rgba8 empty = image.At(px(7), py(2.75));
  EXPECT_EQ(empty.r + empty.g + empty.b, 3 * 255);
}

TEST(RenderChart, RejectsMismatchedSeries) {
  ChartSpec spec;
  spec.series.push_back({"bad", {}, {0, 1}, {1}, false, false});
  EXPECT_THROW(RenderChart(spec), std::invalid_argument);
}

}  // namespace
}  // namespace nudge::render

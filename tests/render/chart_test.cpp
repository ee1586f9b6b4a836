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

TEST(PenetrationChart, ThreeSeriesFromPlainInput) {
  PenetrationSeries s;
  s.part = "tab";
  s.x = {0, 1, 2, 3};
  s.depth = {0, 2.5, 2.5, 0};
  s.used_displacement = {0, 1.6, 1.6, 0};
  s.play = 3;
  const ChartSpec spec = PenetrationChart(s, Units::kMillimetre);
  ASSERT_EQ(spec.series.size(), 3u);
  EXPECT_TRUE(spec.series[2].dashed);
  EXPECT_EQ(spec.series[2].y, (std::vector<double>{3, 3}));
  const Image image = RenderChart(spec);
  test::SaveForInspection(image, "penetration_chart.png");
  EXPECT_EQ(image.width, 1200);
}

TEST(RenderChart, RejectsMismatchedSeries) {
  ChartSpec spec;
  spec.series.push_back({"bad", {}, {0, 1}, {1}, false, false});
  EXPECT_THROW(RenderChart(spec), std::invalid_argument);
}

}  // namespace
}  // namespace nudge::render

// The removal region's outline (render/removal_region_outline.h) against the region worked
// out by hand on three boxes: parts' box x -5..30, y -5..5, z -5..5; robot box 10 x 10 x 10,
// so the default margin is a tenth of sqrt(300).

#include "render/removal_region_outline.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "render/colour.h"
#include "render/scene_views.h"
#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

const double kMargin = 0.1 * std::sqrt(300.0);

TEST(RemovalRegionOutline, PoseGoalHasNone) {
  const RegionOutline outline = RemovalRegionOutline(test::ThreeBoxes(), 0.1, 1.0);
  EXPECT_TRUE(outline.lines.empty());
  EXPECT_TRUE(outline.arrows.empty());
}

TEST(RemovalRegionOutline, DirectionIsTheBoundaryPlaneOverTheAssembly) {
  Scene scene = test::ThreeBoxes();
  scene.removal = RemovalGoal{Eigen::Vector3d::UnitZ(), std::nullopt, std::nullopt};
  const RegionOutline outline = RemovalRegionOutline(scene, 0.1, 2.0);
  ASSERT_EQ(outline.lines.size(), 1u);
  const std::vector<Eigen::Vector3d>& loop = outline.lines[0].points;
  ASSERT_EQ(loop.size(), 5u);  // closed
  EXPECT_TRUE(loop.front().isApprox(loop.back()));
  std::set<std::pair<double, double>> corners;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(loop[k].z(), 5.0 + kMargin, 1e-9);
    corners.insert({std::round(loop[k].x() * 1e6) / 1e6, std::round(loop[k].y() * 1e6) / 1e6});
  }
  EXPECT_EQ(corners, (std::set<std::pair<double, double>>{{-5, -5}, {30, -5}, {30, 5}, {-5, 5}}));
  ASSERT_EQ(outline.arrows.size(), 1u);
  EXPECT_TRUE(outline.arrows[0].from.isApprox(Eigen::Vector3d(12.5, 0, 5.0 + kMargin)));
  EXPECT_TRUE(outline.arrows[0].to.isApprox(Eigen::Vector3d(12.5, 0, 7.0 + kMargin)));
  EXPECT_NE(outline.legend.find("beyond this plane"), std::string::npos) << outline.legend;
}

TEST(RemovalRegionOutline, AnyDirectionIsTheGrownBox) {
  Scene scene = test::ThreeBoxes();
  scene.removal = RemovalGoal{};
  const RegionOutline outline = RemovalRegionOutline(scene, 0.1, 2.0);
  ASSERT_EQ(outline.lines.size(), 6u);  // two loops and four edges: the box's 12 edges
  Aabb drawn;
  for (const Polyline& line : outline.lines)
    for (const Eigen::Vector3d& p : line.points) drawn.Extend(p);
  EXPECT_TRUE(drawn.min.isApprox(Eigen::Vector3d(-5 - kMargin, -5 - kMargin, -5 - kMargin)));
  EXPECT_TRUE(drawn.max.isApprox(Eigen::Vector3d(30 + kMargin, 5 + kMargin, 5 + kMargin)));
  EXPECT_TRUE(outline.arrows.empty());
}

TEST(RemovalRegionOutline, OverviewDrawsItWithALegendEntry) {
  Scene scene = test::ThreeBoxes();
  scene.removal = RemovalGoal{Eigen::Vector3d::UnitZ(), 2.0, std::nullopt};
  const PictureView view = OverviewView(scene, {}, {});
  bool line = false;
  for (const Polyline& l : view.scene.polylines)
    line = line || (l.colour.r == Palette::kRegion.r && l.colour.g == Palette::kRegion.g);
  EXPECT_TRUE(line);
  bool legend = false;
  for (const LegendEntry& e : view.overlay.legend) legend = legend || e.text.find("removal region") != std::string::npos;
  EXPECT_TRUE(legend);
  // The plane is framed: its corners are among the framed points.
  bool framed = false;
  for (const Eigen::Vector3d& p : view.framed_points_W) framed = framed || std::abs(p.z() - 7.0) < 1e-9;
  EXPECT_TRUE(framed);
}

}  // namespace
}  // namespace nudge::render

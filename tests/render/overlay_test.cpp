#include "render/overlay.h"

#include <gtest/gtest.h>

#include "render/font.h"
#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

int DarkPixels(const Image& image, const OverlayLayout::Box& box) {
  int n = 0;
  for (int y = static_cast<int>(box.y); y < static_cast<int>(box.y + box.h); ++y)
    for (int x = static_cast<int>(box.x); x < static_cast<int>(box.x + box.w); ++x)
      if (image.Contains(x, y)) {
        const Rgba8 c = image.At(x, y);
        if (c.r < 90 && c.g < 90 && c.b < 90) ++n;
      }
  return n;
}

TEST(PictureFont, IsDejaVuSansThroughFontconfig) {
  const FontInfo font = PictureFont();
  EXPECT_NE(font.family.find("DejaVu Sans"), std::string::npos) << font.family;
  EXPECT_NE(font.file.find("DejaVuSans"), std::string::npos) << font.file;
  EXPECT_TRUE(std::filesystem::exists(font.file)) << font.file;
}

TEST(NiceLength, OneTwoFive) {
  EXPECT_DOUBLE_EQ(NiceLength(1.0), 1.0);
  EXPECT_DOUBLE_EQ(NiceLength(2.3), 2.0);
  EXPECT_DOUBLE_EQ(NiceLength(4.0), 5.0);
  EXPECT_DOUBLE_EQ(NiceLength(0.08), 0.1);
  EXPECT_DOUBLE_EQ(NiceLength(37.0), 50.0);
  EXPECT_DOUBLE_EQ(NiceLength(140.0), 100.0);
}

TEST(DrawOverlay, LegendScaleBarAndLabelsHaveText) {
  Image image(1600, 1200, {255, 255, 255, 255});
  Camera camera;  // orthographic, half height 1: 600 px per unit
  camera.eye = {0, -10, 0};
  camera.half_height = 1.0;
  Overlay overlay;
  overlay.title = "title";
  overlay.legend = {{Palette::kRobot, "robot"}, {Palette::kActive, "active part"}};
  overlay.labels = {{Eigen::Vector3d(0, 0, 0), "tab", "moved 1.6 mm towards +x", Palette::kActive}};
  overlay.units = "mm";
  const OverlayLayout layout = DrawOverlay(image, overlay, camera);
  test::SaveForInspection(image, "overlay.png");
  ASSERT_GT(layout.legend.w, 0);
  EXPECT_GT(DarkPixels(image, layout.legend), 100) << "legend text";
  ASSERT_EQ(layout.labels.size(), 1u);
  EXPECT_GT(DarkPixels(image, layout.labels[0]), 100) << "label text";
  EXPECT_GT(DarkPixels(image, layout.scale_bar), 100) << "scale bar";
  // The legend is in the bottom-left corner, the scale bar in the bottom-right one.
  EXPECT_LT(layout.legend.x, 100);
  EXPECT_GT(layout.legend.y + layout.legend.h, 1100);
  EXPECT_GT(layout.scale_bar.x, 800);
  // A fifth of 1600 px at 600 px per unit is 0.53 units: the bar is 0.5 units, 300 px.
  EXPECT_DOUBLE_EQ(layout.scale_bar_length, 0.5);
  EXPECT_NEAR(layout.scale_bar_pixels, 300.0, 1e-9);
  // Background elsewhere, e.g. the middle of the right edge.
  EXPECT_EQ(image.At(1590, 600), (Rgba8{255, 255, 255, 255}));
}

TEST(DrawOverlay, LabelsDoNotOverlapEachOther) {
  Image image(800, 600, {255, 255, 255, 255});
  Camera camera;
  camera.eye = {0, -10, 0};
  camera.half_height = 1.0;
  Overlay overlay;
  overlay.scale_bar = false;
  for (int i = 0; i < 5; ++i)
    overlay.labels.push_back({Eigen::Vector3d(0.05 * i, 0, 0), "part-" + std::to_string(i), "passive", Palette::kText});
  const OverlayLayout layout = DrawOverlay(image, overlay, camera);
  ASSERT_EQ(layout.labels.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = i + 1; j < 5; ++j) {
      const auto& a = layout.labels[i];
      const auto& b = layout.labels[j];
      const bool overlap = a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
      EXPECT_FALSE(overlap) << i << " and " << j;
    }
}

}  // namespace
}  // namespace nudge::render

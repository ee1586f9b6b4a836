// Headless rendering checks through the OSMesa backend.
//
// Golden image: tests/data/render/three_boxes_golden.png is ThreeBoxesGolden's scene at
// 160 x 120 with 4x multisampling. To regenerate it after an intended change of the
// shading, run the test with NUDGE_UPDATE_GOLDEN=1 in the environment
//   NUDGE_UPDATE_GOLDEN=1 ./nudge_render_tests --gtest_filter='Renderer.GoldenImage*'
// look at the new file, and commit it.

#include "render/renderer.h"

#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "render/png.h"
#include "render/scene_views.h"
#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

using test::Classify;
using test::Role;

RenderScene BoxScene(const Colour& front_colour) {
  RenderScene s;
  const std::size_t box = s.AddMesh(test::Box({-1, -1, -1}, {1, 1, 1}));
  Pose back;
  back.position = {0, 5, 0};  // further from a camera on -y
  s.objects.push_back({box, back, Palette::kRobot, Shading::kFlat});
  Pose front;
  front.position = {0.5, 0, 0};
  s.objects.push_back({box, front, front_colour, Shading::kFlat});
  s.camera.eye = {0, -20, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.half_height = 2.0;
  s.camera.near = 1;
  s.camera.far = 50;
  return s;
}

TEST(Renderer, DescribesItsBackend) {
  const std::string d = test::SharedRenderer().Description();
  EXPECT_NE(d.find("OSMesa"), std::string::npos) << d;
  EXPECT_GE(test::SharedRenderer().MaxImageSize(), 4096);
}

TEST(Renderer, ImageHasExactlyTheRequestedSize) {
  const RenderScene s = BoxScene(Palette::kActive);
  for (const auto& [w, h] : {std::pair{1600, 1200}, {333, 77}, {1, 1}, {64, 480}}) {
    const Image image = test::SharedRenderer().Render(s, {w, h, 4});
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    EXPECT_EQ(image.rgba.size(), static_cast<std::size_t>(w) * h * 4);
  }
}

TEST(Renderer, BackgroundWhereNothingIsAndObjectsWhereTheyAre) {
  const RenderScene s = BoxScene(Palette::kActive);
  const Image image = test::SharedRenderer().Render(s, {400, 300, 4});
  // Half height 2 over 300 pixels: 75 px per unit; the front box spans x in [-0.5, 1.5].
  const Camera& c = s.camera;
  EXPECT_EQ(test::RoleAt(image, c.ToPixel({0.5, 0, 0}, 400, 300)), Role::kActive);
  // The back box shows beside the front one (x in [-1, -0.5]).
  EXPECT_EQ(test::RoleAt(image, c.ToPixel({-0.8, 5, 0}, 400, 300)), Role::kRobot);
  // Well outside both boxes: exactly the background.
  for (const auto& p : {Eigen::Vector3d(-2.4, 0, 1.8), Eigen::Vector3d(2.4, 0, -1.8), Eigen::Vector3d(0, 0, 1.5)}) {
    const Eigen::Vector3d q = c.ToPixel(p, 400, 300);
    EXPECT_EQ(image.At(static_cast<int>(q.x()), static_cast<int>(q.y())), (Rgba8{255, 255, 255, 255}));
  }
}

TEST(Renderer, TranslucentObjectShowsWhatIsBehindIt) {
  // A translucent grey box in front of the blue one: where they overlap the pixel is a
  // mix, bluer than the grey alone and lighter than the blue alone.
  RenderScene s = BoxScene(Palette::kPassive);
  s.objects[1].pose.position = {0, 0, 0};
  const Image mixed = test::SharedRenderer().Render(s, {200, 150, 1});
  RenderScene only_back = s;
  only_back.objects.pop_back();
  const Image back = test::SharedRenderer().Render(only_back, {200, 150, 1});
  const Rgba8 m = mixed.At(100, 75), b = back.At(100, 75);
  EXPECT_GT(m.b, m.r + 20) << "the blue box must show through";
  EXPECT_GT(m.r, b.r + 20) << "the grey box must tint it";
}

TEST(Renderer, TranslucentOrderDoesNotDependOnListOrder) {
  RenderScene s;
  const std::size_t box = s.AddMesh(test::Box({-1, -1, -1}, {1, 1, 1}));
  Pose a, b;
  a.position = {0, 0, 0};
  b.position = {0.7, 3, 0.4};
  s.objects = {{box, a, Palette::kActiveGhost, Shading::kFlat}, {box, b, Palette::kRobotGhost, Shading::kFlat}};
  s.camera.eye = {0, -20, 0};
  s.camera.half_height = 2.5;
  s.camera.near = 1;
  s.camera.far = 50;
  RenderScene swapped = s;
  std::swap(swapped.objects[0], swapped.objects[1]);
  EXPECT_EQ(test::SharedRenderer().Render(s, {120, 90, 4}).rgba,
            test::SharedRenderer().Render(swapped, {120, 90, 4}).rgba);
}

TEST(Renderer, MultisamplingSmoothsEdges) {
  const RenderScene s = BoxScene(Palette::kActive);
  // Count pixels that are neither background nor a face colour seen without AA: with one
  // sample every pixel is one of a few flat colours; with four, edges take in-between ones.
  const auto distinct = [](const Image& im) {
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < im.rgba.size(); i += 4)
      colours.insert(im.rgba[i] << 16 | im.rgba[i + 1] << 8 | im.rgba[i + 2]);
    return colours.size();
  };
  RenderScene tilted = s;
  tilted.objects[1].pose.rotation = RotationFromRpyDeg(20, 10, 35);
  const std::size_t one = distinct(test::SharedRenderer().Render(tilted, {200, 150, 1}));
  const std::size_t four = distinct(test::SharedRenderer().Render(tilted, {200, 150, 4}));
  EXPECT_GT(four, one + 10) << one << " vs " << four;
}

TEST(Renderer, SmoothShadingDiffersFromFlatOnACurvedMesh) {
  RenderScene s;
  s.objects.clear();
  RenderScene smooth;
  for (RenderScene* r : {&s, &smooth}) {
    const std::size_t tube = r->AddMesh([] {
      TriangleMesh m;
      const int n = 12;
      for (int i = 0; i < n; ++i) {
        const double a = 2 * 3.14159265358979 * i / n;
        m.vertices.emplace_back(std::cos(a), std::sin(a), -1);
        m.vertices.emplace_back(std::cos(a), std::sin(a), 1);
      }
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = (i + 1) % n;
        m.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
        m.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
      }
      return m;
    }());
    r->objects.push_back({tube, Pose{}, Palette::kActive, r == &s ? Shading::kFlat : Shading::kSmooth});
    r->camera.eye = {0, -10, 0};
    r->camera.half_height = 1.5;
    r->camera.near = 1;
    r->camera.far = 30;
  }
  const Image flat_image = test::SharedRenderer().Render(s, {160, 120, 1});
  const Image smooth_image = test::SharedRenderer().Render(smooth, {160, 120, 1});
  // Along the middle row flat shading has runs of equal colour (one per facet); smooth
  // shading changes almost from pixel to pixel.
  const auto changes = [](const Image& im) {
    int n = 0;
    for (int x = 1; x < im.width; ++x)
      if (!(im.At(x, im.height / 2) == im.At(x - 1, im.height / 2))) ++n;
    return n;
  };
  EXPECT_GT(changes(smooth_image), 2 * changes(flat_image));
}

TEST(Renderer, RejectsBadInput) {
  Renderer& r = test::SharedRenderer();
  RenderScene s = BoxScene(Palette::kActive);
  EXPECT_THROW(r.Render(s, {0, 10, 4}), std::invalid_argument);
  EXPECT_THROW(r.Render(s, {10, 100000, 4}), std::invalid_argument);
  EXPECT_THROW(r.Render(s, {10, 10, 0}), std::invalid_argument);
  RenderScene bad_mesh = s;
  bad_mesh.objects[0].mesh = 7;
  EXPECT_THROW(r.Render(bad_mesh, {10, 10, 1}), std::invalid_argument);
  RenderScene bad_colour = s;
  bad_colour.objects[0].colour.a = 1.5;
  EXPECT_THROW(r.Render(bad_colour, {10, 10, 1}), std::invalid_argument);
  RenderScene bad_camera = s;
  bad_camera.camera.near = 0;
  EXPECT_THROW(r.Render(bad_camera, {10, 10, 1}), std::invalid_argument);
  RenderScene parallel_up = s;
  parallel_up.camera.up = {0, 1, 0};
  EXPECT_THROW(r.Render(parallel_up, {10, 10, 1}), std::invalid_argument);
}

TEST(Renderer, GoldenImageOfThreeBoxes) {
  const Scene scene = test::ThreeBoxes();
  Configuration c;
  c.robot = scene.robot.start;
  c.offsets = {Eigen::Vector3d(0, 0, 2.5)};
  ViewOptions options;
  options.width = 160;
  options.height = 120;
  const PictureView view = ConfigurationView(scene, c, "", options);
  const Image image = test::SharedRenderer().Render(view.scene, {160, 120, 4});
  const std::filesystem::path golden = std::filesystem::path(NUDGE_TEST_DATA_DIR) / "render/three_boxes_golden.png";
  if (std::getenv("NUDGE_UPDATE_GOLDEN")) {
    WritePng(golden, image);
    GTEST_SKIP() << "wrote " << golden;
  }
  const Image expected = ReadPng(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  // Tolerance: software rasterisers may differ by rounding at edges; every channel within
  // 24 everywhere but at most 1% of the pixels, and the mean difference below 1 level.
  std::size_t off = 0;
  double sum = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(image.rgba[i + k]) - int(expected.rgba[i + k]));
      worst = std::max(worst, d);
      sum += d;
    }
    if (worst > 24) ++off;
  }
  const std::size_t pixels = image.rgba.size() / 4;
  EXPECT_LE(off, pixels / 100) << off << " pixels differ by more than 24";
  EXPECT_LT(sum / (3.0 * pixels), 1.0);
  // And the golden image is not blank: it holds the three role colours.
  std::set<Role> roles;
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) roles.insert(Classify(expected.At(x, y)));
  EXPECT_TRUE(roles.count(Role::kRobot) && roles.count(Role::kActive) && roles.count(Role::kPassive) &&
              roles.count(Role::kActiveGhost));
}

}  // namespace
}  // namespace nudge::render

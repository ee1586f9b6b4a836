#pragma once
// Shared by the render tests: one OSMesa renderer per test process, the slot-tab scene
// with a hand-made path (its README's witness path), a small hand-made scene, and pixel
// classification by role colour (hue and saturation, so shading does not matter).
//
// Pictures the tests render are also written to NUDGE_BINARY_DIR/render_test_output/ so a
// person can look at them.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/scene/scene.h"
#include "core/scene/scene_file.h"
#include "core/space/plan_result.h"
#include "render/image.h"
#include "render/png.h"
#include "render/renderer.h"

namespace nudge::render::test {

inline Renderer& SharedRenderer() {
  static std::unique_ptr<Renderer> renderer = MakeRenderer();
  return *renderer;
}

inline Scene SlotTab() { return LoadSceneFile(std::filesystem::path(NUDGE_SOURCE_DIR) / "models/slot-tab/scene.yaml"); }

/// The slot-tab README's witness path: the peg pushed to x = -0.4 and up through the
/// hole, the tab at +1.7 along x while the peg passes (configurations 1 and 2).
inline Path SlotTabPath() {
  Path path(4);
  const double xs[] = {0, -0.4, -0.4, 0}, zs[] = {-60, -60, 60, 60};
  const double tab[] = {0, 1.7, 1.7, 0};
  for (int i = 0; i < 4; ++i) {
    path[i].robot.position = Eigen::Vector3d(xs[i], 0, zs[i]);
    path[i].offsets = {Eigen::Vector3d(tab[i], 0, 0)};
  }
  return path;
}

inline TriangleMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  // Outward-facing, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

/// A flat square of side `size` centred on the origin at z = 0, as an n x n grid of
/// squares of two triangles each: a mesh with many triangles.
inline TriangleMesh Sheet(int n, double size = 1.0) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.emplace_back(size * (double(i) / n - 0.5), size * (double(j) / n - 0.5), 0.0);
  const auto v = [&](int a, int b) { return static_cast<std::uint32_t>(a * (n + 1) + b); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

/// Three boxes side by side along x, 20 apart: the robot (a 10-cube at x = -25), an
/// active part (a 10-cube at 0, play 3) and a passive one (a 10-cube at 25).
inline Scene ThreeBoxes() {
  Scene s;
  s.name = "three-boxes";
  s.units = Units::kMillimetre;
  s.robot.name = "robot";
  s.robot.mesh = Box({-5, -5, -5}, {5, 5, 5});
  s.robot.start.position = {-25, 0, 0};
  s.robot.goal.position = {-25, 0, 30};
  Part active;
  active.name = "active";
  active.mesh = Box({-5, -5, -5}, {5, 5, 5});
  active.play = 3;
  Part passive;
  passive.name = "passive";
  passive.mesh = Box({-5, -5, -5}, {5, 5, 5});
  passive.pose.position = {25, 0, 0};
  s.parts = {active, passive};
  s.bounds = DefaultBounds(s);
  return s;
}

enum class Role { kBackground, kRobot, kActive, kActiveGhost, kPassive, kDark, kOther };

inline const char* RoleName(Role r) {
  switch (r) {
    case Role::kBackground: return "background";
    case Role::kRobot: return "robot";
    case Role::kActive: return "active";
    case Role::kActiveGhost: return "active ghost";
    case Role::kPassive: return "passive";
    case Role::kDark: return "dark";
    case Role::kOther: return "other";
  }
  return "?";
}

/// Classifies a pixel by hue, saturation and value (see render/colour.h's Palette).
inline Role Classify(Rgba8 c) {
  if (c.r == 255 && c.g == 255 && c.b == 255) return Role::kBackground;
  const double r = c.r / 255.0, g = c.g / 255.0, b = c.b / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const double v = mx, s = mx > 0 ? (mx - mn) / mx : 0.0;
  if (v < 0.3) return Role::kDark;
  double h = 0.0;
  if (mx - mn > 1e-9) {
    if (mx == r) h = 60.0 * std::fmod((g - b) / (mx - mn) + 6.0, 6.0);
    else if (mx == g) h = 60.0 * ((b - r) / (mx - mn) + 2.0);
    else h = 60.0 * ((r - g) / (mx - mn) + 4.0);
  }
  if (s < 0.12) return Role::kPassive;
  if (h >= 15 && h <= 45) return s >= 0.5 ? Role::kActive : Role::kActiveGhost;
  if (h >= 200 && h <= 240 && s >= 0.4) return Role::kRobot;
  return Role::kOther;
}

inline Role RoleAt(const Image& image, const Eigen::Vector3d& pixel) {
  return Classify(image.At(static_cast<int>(pixel.x()), static_cast<int>(pixel.y())));
}

inline void SaveForInspection(const Image& image, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(NUDGE_BINARY_DIR) / "render_test_output";
  std::filesystem::create_directories(dir);
  WritePng(dir / name, image);
}

}  // namespace nudge::render::test

#include "tools/bench/render_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <unistd.h>

#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/analysis/plan_report.h"
#include "core/plan/planner.h"
#include "core/scene/scene_loader.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"
#include "render/plan_pictures.h"
#include "render/png.h"
#include "render/renderer.h"
#include "tools/bench/bundled_scenes.h"
#include "tools/bench/run_statistics.h"

namespace nudge::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// A torus of major radius R, minor radius r, with n x m quads (2 n m triangles).
TriangleMesh Torus(double R, double r, int n, int m) {
  TriangleMesh mesh;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      mesh.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                 r * std::sin(v));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const auto id = [&](int a, int b) { return static_cast<std::uint32_t>((a % n) * m + (b % m)); };
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

TriangleMesh TorusWithTriangles(std::int64_t triangles, double R, double r) {
  const std::int64_t quads = std::max<std::int64_t>(triangles / 2, 16);
  const int m = std::max(4, static_cast<int>(std::sqrt(quads * r / R)));
  const int n = std::max(4, static_cast<int>(quads / m));
  return Torus(R, r, n, m);
}

int MillionTriangles(render::Renderer& renderer, const RenderBenchOptions& o) {
  using namespace render;
  RenderScene scene;
  const std::size_t robot = scene.AddMesh(TorusWithTriangles(o.triangles / 4, 30, 8));
  const std::size_t active = scene.AddMesh(TorusWithTriangles(o.triangles / 4, 20, 6));
  const std::size_t passive = scene.AddMesh(TorusWithTriangles(o.triangles - 2 * (o.triangles / 4), 45, 12));
  Pose p_robot;
  p_robot.position = {-10, 0, 10};
  p_robot.rotation = RotationFromRpyDeg(60, 0, 0);
  Pose p_active;
  p_active.position = {25, 5, -5};
  p_active.rotation = RotationFromRpyDeg(0, 70, 20);
  scene.objects = {{robot, p_robot, Palette::kRobot, Shading::kFlat},
                   {active, p_active, Palette::kActive, Shading::kFlat},
                   {passive, Pose{}, Palette::kPassive, Shading::kFlat}};
  std::vector<Eigen::Vector3d> corners;
  const Aabb box = scene.WorldBounds();
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(i & 1 ? box.max.x() : box.min.x(), i & 2 ? box.max.y() : box.min.y(),
                         i & 4 ? box.max.z() : box.min.z());
  scene.camera = FrameCamera(corners, Eigen::Vector3d(-0.9, 1.3, -0.8), Eigen::Vector3d::UnitZ(),
                             static_cast<double>(o.width) / o.height);
  RenderSettings settings{o.width, o.height, o.samples};

  std::printf("render: %zu triangles (robot %zu, active %zu, passive translucent %zu) at %dx%d, %d samples\n",
              scene.TriangleCount(), scene.meshes[robot].TriangleCount(), scene.meshes[active].TriangleCount(),
              scene.meshes[passive].TriangleCount(), o.width, o.height, o.samples);
  std::printf("  backend: %s\n", renderer.Description().c_str());
  std::vector<double> times;
  Image image;
  for (int k = 0; k < std::max(1, o.repeats) + 1; ++k) {
    renderer.ReleaseCachedMeshes();  // each timed render tessellates and uploads again
    const auto t0 = Clock::now();
    image = renderer.Render(scene, settings);
    times.push_back(Since(t0));
  }
  const double first = times.front();
  times.erase(times.begin());
  std::vector<double> cached;
  for (int k = 0; k < std::max(1, o.repeats); ++k) {
    const auto t0 = Clock::now();
    image = renderer.Render(scene, settings);
    cached.push_back(Since(t0));
  }
  const auto t0 = Clock::now();
  const std::string png = EncodePng(image);
  const double png_s = Since(t0);
  const double median = Median(times);
  std::printf("  first render %.3f s; median of %zu renders %.3f s (min %.3f, max %.3f); target < 2 s: %s\n", first,
              times.size(), median, *std::min_element(times.begin(), times.end()),
              *std::max_element(times.begin(), times.end()), median < 2.0 ? "met" : "MISSED");
  std::printf("  with the meshes kept on the renderer's side (later pictures of a report): median %.3f s\n",
              Median(cached));
  std::printf("  PNG encoding %.3f s (%zu bytes)\n", png_s, png.size());
  if (!o.output_dir.empty()) {
    fs::create_directories(o.output_dir);
    WritePng(fs::path(o.output_dir) / "million-triangles.png", image);
  }
  return 0;
}

int PlanShare(const RenderBenchOptions& o) {
  const std::vector<std::string> scenes = o.scenes.empty() ? BundledSceneFiles() : o.scenes;
  fs::path dir = o.output_dir.empty() ? fs::temp_directory_path() / ("nudge-bench-render-" + std::to_string(getpid()))
                                      : fs::path(o.output_dir);
  std::unique_ptr<render::Renderer> renderer = render::MakeRenderer();
  std::printf("\nshare of `nudge plan` spent on pictures (search + post-processing vs. pictures and chart)\n");
  std::printf("%-14s %-10s %10s %10s %10s %8s %9s\n", "scene", "status", "plan s", "pictures s", "total s",
              "share", "pictures");
  for (const std::string& file : scenes) {
    Scene scene;
    try {
      scene = LoadScene(file);
    } catch (const InputError& e) {
      std::cerr << "nudge-bench render: " << e.what() << "\n";
      return 2;
    }
    PlannerOptions options = scene.planner;
    options.time_limit_s = o.time_limit_s;
    if (!options.resolution) options.resolution = DefaultResolution(scene);
    if (!options.range) options.range = DefaultRange(scene);
    const auto t0 = Clock::now();
    std::unique_ptr<CollisionChecker> checker = collision::MakeChecker(scene, collision::Backend::kBullet);
    const StopCondition stop(options.time_limit_s, options.max_iterations);
    // The search and post-processing as `nudge plan` runs them (the depth pass is left out:
    // this compares the pictures with the planning).
    const PlanReport report = MakePlanReport(scene, options, checker->BackendName(),
                                             SolveAndAnalyse(scene, options, *checker, stop, SolveSettings{}));
    const double plan_s = Since(t0);
    const fs::path scene_dir = dir / scene.name;
    fs::create_directories(scene_dir);
    const auto t1 = Clock::now();
    const auto pictures = render::WritePlanPictures(*renderer, scene, report, scene_dir);
    const double pictures_s = Since(t1);
    std::printf("%-14s %-10s %10.3f %10.3f %10.3f %7.1f%% %9zu\n", scene.name.c_str(), ToString(report.status).c_str(), plan_s,
                pictures_s, plan_s + pictures_s, 100.0 * pictures_s / (plan_s + pictures_s), pictures.size());
  }
  std::printf("pictures in %s\n", dir.string().c_str());
  return 0;
}

}  // namespace

int RunRenderBenchmark(const RenderBenchOptions& o) {
  if (o.triangles < 100 || o.width < 16 || o.height < 16 || o.samples < 1 || o.repeats < 1) {
    std::cerr << "nudge-bench render: --triangles >= 100, sizes >= 16, samples and repeats >= 1\n";
    return 2;
  }
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = render::MakeRenderer();
  } catch (const std::runtime_error& e) {
    std::cerr << "nudge-bench render: " << e.what() << "\n";
    return 4;
  }
  if (const int rc = MillionTriangles(*renderer, o)) return rc;
  renderer.reset();
  if (o.plan_share) return PlanShare(o);
  return 0;
}

void RenderCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("render", "Time offscreen rendering: a generated 1-million-triangle scene at "
                                          "1600x1200, and (--plan-share) the pictures' share of `nudge plan`");
  command_->add_option("--triangles", options_.triangles, "Triangles of the generated scene");
  command_->add_option("--width", options_.width, "Picture width");
  command_->add_option("--height", options_.height, "Picture height");
  command_->add_option("--samples", options_.samples, "Multisampling samples");
  command_->add_option("--repeats", options_.repeats, "Timed renders (after one warm-up)");
  command_->add_flag("--plan-share", options_.plan_share, "Also time plan pictures on the bundled scenes");
  command_->add_option("--scene", options_.scenes, "Scenes for --plan-share (default: every bundled scene)");
  command_->add_option("--time-limit", options_.time_limit_s, "Planner time limit per scene (s)");
  command_->add_option("--output", options_.output_dir, "Folder to leave the pictures in");
}

}  // namespace nudge::bench

#include "tools/bench/load_benchmark.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "tools/bench/assembly_measurement.h"
#include "tools/bench/benchmark_assembly.h"
#include "tools/bench/benchmark_assembly_step.h"
#include "tools/bench/load_measurement.h"
#include "tools/bench/run_statistics.h"

namespace nudge::bench {
namespace {

struct Series {
  std::vector<double> peak_mib;
  std::vector<double> seconds;
};

/// `runs` loads of `scene`; false (and a message) when one failed.
bool Measure(const std::filesystem::path& scene, std::size_t triangles, int runs, Series& out) {
  for (int r = 0; r < runs; ++r) {
    const LoadMeasurement m = MeasureSceneLoad(scene, triangles);
    if (m.peak_rss_kb < 0) {
      std::fprintf(stderr, "nudge-bench load: loading %s failed\n", scene.c_str());
      return false;
    }
    out.peak_mib.push_back(static_cast<double>(m.peak_rss_kb) / 1024.0);
    out.seconds.push_back(m.seconds);
  }
  return true;
}

const char* Verdict(bool pass) { return pass ? "PASS" : "FAIL"; }

int RunAssemblyBenchmark(const LoadBenchOptions& o, const std::filesystem::path& dir) {
  const auto began = std::chrono::steady_clock::now();
  const std::filesystem::path folder = o.assembly_dir.empty() ? dir / "assembly" : std::filesystem::path(o.assembly_dir);
  WrittenAssembly written;
  WrittenStepAssembly step;
  if (o.step) {
    step = WriteAssemblyStep(GearboxLayout(o.assembly_triangles, o.assembly_parts), folder, o.step_angular_deg);
    written.scene = step.scene;
    written.parts = step.parts;
    written.files = step.products;
  } else {
    written = WriteAssemblyMeshes(GearboxLayout(o.assembly_triangles, o.assembly_parts), folder);
  }
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::vector<double> load, build, check, check_peak, plan, search, post, depth, plan_peak, decomposed, solved;
  std::vector<double> load_cpu, build_cpu, check_cpu, solve_cpu, plan_cpu;
  int active = 0;
  std::size_t decomposed_triangles = 0;
  for (int r = 0; r < o.runs; ++r) {
    const AssemblyMeasurement c = MeasureAssembly(written.scene, false, o.time_limit_s, o.seed);
    const AssemblyMeasurement p = MeasureAssembly(written.scene, true, o.time_limit_s, o.seed + static_cast<std::uint64_t>(r));
    if (!c.ok || !p.ok) {
      std::fprintf(stderr, "nudge-bench load: measuring %s failed\n", written.scene.c_str());
      return 1;
    }
    load.push_back(c.load_s);
    build.push_back(c.build_s);
    check.push_back(c.total_s);
    check_peak.push_back(static_cast<double>(c.peak_rss_kb) * 1024.0);
    plan.push_back(p.total_s);
    search.push_back(p.search_s);
    post.push_back(p.post_s);
    depth.push_back(p.depth_s);
    plan_peak.push_back(static_cast<double>(p.peak_rss_kb) * 1024.0);
    decomposed.push_back(p.decomposed);
    load_cpu.push_back(c.load_cpu_s);
    build_cpu.push_back(c.build_cpu_s);
    check_cpu.push_back(c.total_cpu_s);
    solve_cpu.push_back(p.plan_cpu_s);
    plan_cpu.push_back(p.total_cpu_s);
    solved.push_back(p.solved);
    active = p.active_parts;
    decomposed_triangles = p.decomposed_triangles;
    if (o.step) {  // OCCT's tessellation: the count is the loaded one
      written.triangles = c.triangles;
      written.unique_triangles = c.unique_triangles;
    }
  }
  if (o.step)
    std::printf("The same layout as one STEP file (tools/bench/benchmark_assembly_step.h): %zu products, %.1f MB,\n"
                "written through OCCT in %.1f s; `nudge import` %.1f s; tessellation angle %.3g deg (OCCT's\n"
                "count below, as loaded).\n",
                step.products, static_cast<double>(std::filesystem::file_size(step.step)) / 1e6, step.write_s,
                step.import_s, o.step_angular_deg);
  const auto all = static_cast<double>(written.triangles), unique = static_cast<double>(written.unique_triangles);
  double load_average[1] = {-1.0};
  getloadavg(load_average, 1);
  std::printf("Load average at the end (1 minute): %.1f on %ld cores.\n", load_average[0], sysconf(_SC_NPROCESSORS_ONLN));
  std::printf("A generated gearbox-like assembly (tools/bench/benchmark_assembly.h): %zu parts, %zu triangles as\n"
              "placed, %zu in %zu distinct %s (written in %.1f s); %d active parts. Medians of %d\n"
              "runs, each stage sequence in a fresh child process.\n\n",
              written.parts, written.triangles, written.unique_triangles, written.files,
              o.step ? "STEP products" : "binary STL files", write_s, active, o.runs);
  std::printf("| figure | value | target |\n| --- | ---: | --- |\n");
  if (o.step)  // the angle decides the count: it must be the size asked for, as loaded
    std::printf("| triangles as placed, OCCT's tessellation | %zu | >= %zu: %s |\n", written.triangles,
                o.assembly_triangles, Verdict(written.triangles >= o.assembly_triangles));
  std::printf("| load (LoadScene: YAML, mesh readers, cleanup) | %.2f s | |\n", Median(load));
  std::printf("| collision trees (Bullet checker) | %.2f s | |\n", Median(build));
  std::printf("| load and check, in all | %.2f s | <= 20 s: %s |\n", Median(check), Verdict(Median(check) <= 20.0));
  std::printf("| peak RSS, load and check | %.0f MiB | |\n", Median(check_peak) / 1048576.0);
  std::printf("| bytes per triangle as placed, load and check | %.0f | <= 250: %s |\n", Median(check_peak) / all,
              Verdict(Median(check_peak) / all <= 250.0));
  std::printf("| bytes per distinct triangle, load and check | %.0f | |\n", Median(check_peak) / unique);
  std::printf("| plan, in all (load to depth pass; solved %.0f of %d) | %.2f s | <= 60 s: %s |\n",
              [&] { double n = 0; for (double s : solved) n += s; return n; }(), o.runs, Median(plan),
              Verdict(Median(plan) <= 60.0));
  std::printf("| search | %.2f s | |\n| post-processing | %.2f s | |\n", Median(search), Median(post));
  std::printf("| penetration-depth pass | %.2f s | <= 10 s: %s |\n", Median(depth), Verdict(Median(depth) <= 10.0));
  std::printf("| CPU (user + system): load, trees, load and check in all | %.2f, %.2f, %.2f s | |\n", Median(load_cpu),
              Median(build_cpu), Median(check_cpu));
  std::printf("| CPU: search, post-processing and depth pass; plan in all | %.2f; %.2f s | |\n", Median(solve_cpu),
              Median(plan_cpu));
  std::printf("| bodies decomposed (robot and active parts) | %.0f of %d (%zu triangles) | near the path only |\n",
              Median(decomposed), active + 1, decomposed_triangles);
  std::printf("| peak RSS, plan | %.0f MiB (%.0f bytes per triangle) | <= 250: %s |\n", Median(plan_peak) / 1048576.0,
              Median(plan_peak) / all, Verdict(Median(plan_peak) / all <= 250.0));
  return 0;
}

}  // namespace

int RunLoadBenchmark(const LoadBenchOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path() / ("nudge-bench-load-" + std::to_string(getpid()));
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "nudge-bench load: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  if (o.assembly) {
    int code = 1;
    try {
      code = RunAssemblyBenchmark(o, dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "nudge-bench load: %s\n", e.what());
    }
    fs::remove_all(dir, ec);
    return code;
  }
  // A UV sphere has 2 (rings - 1) segments triangles: 1000 segments and the rings nearest
  // the count asked, met within 1000 (the option starts at 10^4: below that, the few
  // hundred KiB the resident size varies by between runs would be most of the difference).
  const int segments = 1000;
  const double ring_pairs = static_cast<double>(o.triangles) / (2.0 * segments);
  const int rings = static_cast<int>(std::lround(ring_pairs)) + 1;  // at least 6 (N >= 10^4)
  const std::size_t small = WriteSphereStl(dir / "small.stl", 4, 4, 10.0);
  const std::size_t big = WriteSphereStl(dir / "big.stl", rings, segments, 10.0);
  const fs::path robot = dir / "robot.stl";
  WriteSphereStl(robot, 4, 4, 1.0);
  const fs::path small_scene = WriteSceneWithPart(dir, "small", robot, dir / "small.stl");
  const fs::path big_scene = WriteSceneWithPart(dir, "big", robot, dir / "big.stl");
  const double file_mb = static_cast<double>(fs::file_size(dir / "big.stl")) / 1e6;

  Series base, load;
  const bool ok = Measure(small_scene, small, o.runs, base) && Measure(big_scene, big, o.runs, load);
  fs::remove_all(dir, ec);
  if (!ok) return 1;
  const double base_mib = Median(base.peak_mib), peak_mib = Median(load.peak_mib);
  const double per_triangle = (peak_mib - base_mib) * 1024.0 * 1024.0 / static_cast<double>(big - small);
  std::printf("Loading a scene with one part of %zu triangles (binary STL, %.1f MB), medians of %d runs,\n"
              "each in a fresh child process (nudge::LoadScene: YAML, assimp, mesh cleaning)\n\n",
              big, file_mb, o.runs);
  std::printf("| part | peak RSS (MiB) | over baseline (MiB) | bytes per triangle | mesh kept, computed (bytes per triangle) | load time (s) |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: |\n");
  std::printf("| %zu triangles (baseline) | %.1f | - | - | - | %.3f |\n", small, base_mib, Median(base.seconds));
  std::printf("| %zu triangles | %.1f | %.1f | %.0f | 24 | %.3f |\n", big, peak_mib, peak_mib - base_mib,
              per_triangle, Median(load.seconds));
  return 0;
}

void LoadCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("load", "Peak memory and time of loading a scene with a part of N triangles");
  command_->add_option("--triangles", options_.triangles, "About how many triangles the part has")
      ->check(CLI::Range(static_cast<std::size_t>(10000), static_cast<std::size_t>(100000000)));
  command_->add_option("--runs", options_.runs, "Loads per scene (medians are printed)")->check(CLI::PositiveNumber);
  command_->add_flag("--assembly", options_.assembly,
                     "The generated gearbox-like assembly instead: load, check, plan and depth pass");
  command_->add_option("--assembly-triangles", options_.assembly_triangles, "About how many triangles the assembly has")
      ->check(CLI::Range(static_cast<std::size_t>(100000), static_cast<std::size_t>(100000000)));
  command_->add_option("--parts", options_.assembly_parts, "Parts of the assembly")
      ->check(CLI::Range(static_cast<std::size_t>(180), static_cast<std::size_t>(100000)));
  command_->add_option("--time-limit", options_.time_limit_s, "Seconds for the assembly's plan")->check(CLI::PositiveNumber);
  command_->add_option("--seed", options_.seed, "Seed of the assembly's plan (run r uses seed + r)");
  command_->add_flag("--step", options_.step,
                     "With --assembly: write it as STEP through OCCT, `nudge import` it, measure the same");
  command_->add_option("--step-angular-deg", options_.step_angular_deg,
                       "The STEP variant's tessellation angle of every product (degrees)")
      ->check(CLI::Range(0.1, 45.0));
  command_->add_option("--assembly-dir", options_.assembly_dir,
                       "Write the assembly (scene.yaml, meshes/) into this folder and keep it");
}

}  // namespace nudge::bench

#include "tools/bench/assembly_measurement.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <set>
#include <string>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/plan/planner.h"
#include "core/scene/scene_loader.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/config_space.h"
#include "core/space/stop_condition.h"

namespace nudge::bench {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Fills the triangle counts of `m`: every body as placed, and each distinct mesh (its
/// files and CAD product selectors) once.
void CountTriangles(const Scene& scene, AssemblyMeasurement& m) {
  std::set<std::string> seen;
  const auto count = [&](const Body& body) {
    const std::size_t n = body.mesh.TriangleCount();
    m.triangles += n;
    std::string key;
    for (const std::filesystem::path& f : body.mesh_files) key += f.string() + "\n";
    for (const CadMeshSource& c : body.cad_sources) key += c.product.value_or("") + "\n";
    if (seen.insert(key).second) m.unique_triangles += n;
  };
  count(scene.robot);
  for (const Part& p : scene.parts) count(p);
}

double Seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

/// CPU seconds of this process and of its children that have ended (the isolated readers).
double CpuSeconds() {
  struct rusage self {}, children {};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return Seconds(self.ru_utime) + Seconds(self.ru_stime) + Seconds(children.ru_utime) + Seconds(children.ru_stime);
}

/// The child's work; fills `m` (peak and total are the parent's).
void Run(const std::filesystem::path& file, bool plan, double time_limit_s, std::uint64_t seed,
         AssemblyMeasurement& m) {
  auto t = Clock::now();
  double cpu = CpuSeconds();
  const Scene scene = LoadScene(file);
  m.load_s = Since(t);
  m.load_cpu_s = CpuSeconds() - cpu;
  m.active_parts = static_cast<int>(scene.ActivePartIndices().size());
  CountTriangles(scene, m);
  t = Clock::now();
  cpu = CpuSeconds();
  const std::unique_ptr<CollisionChecker> checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  m.build_s = Since(t);
  m.build_cpu_s = CpuSeconds() - cpu;
  PlannerOptions options = scene.planner;
  options.seed = seed;
  options.time_limit_s = time_limit_s;
  options.resolution = options.resolution.value_or(DefaultResolution(scene));
  options.range = options.range.value_or(DefaultRange(scene));
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  t = Clock::now();
  const bool start_free = !checker->InCollision(space.AtRest(scene.robot.start));
  const bool goal_free = !checker->InCollision(space.AtRest(scene.robot.goal));
  m.check_s = Since(t);
  if (!start_free || !goal_free) {
    std::fprintf(stderr, "nudge-bench load: the generated %s is in collision\n", start_free ? "goal" : "start");
    return;
  }
  if (plan) {
    collision::PostPassOptions post;
    post.on_decompose = [&m](const std::string&, std::size_t triangles) {
      ++m.decomposed;
      m.decomposed_triangles += triangles;
    };
    std::unique_ptr<PenetrationDepthAnalyser> analyser;
    SolveSettings solve;
    solve.depth_pass = DepthPass::kReportedPath;
    solve.analyser = [&]() -> PenetrationDepthAnalyser* {
      if (!analyser) analyser = collision::MakePenetrationAnalyser(scene, *checker, post);
      return analyser.get();
    };
    const StopCondition stop(options.time_limit_s, std::nullopt);
    cpu = CpuSeconds();
    const PlanStages stages = SolveAndAnalyse(scene, options, *checker, stop, solve);
    m.plan_cpu_s = CpuSeconds() - cpu;
    m.search_s = stages.search.counters.time_s;
    if (stages.postprocess) m.post_s = stages.postprocess->time_s;
    if (stages.penetration) m.depth_s = stages.penetration->time_s;
    m.solved = ReportStatus(stages) == PlanStatus::kSolved ? 1 : 0;
  }
  m.ok = true;
}

}  // namespace

AssemblyMeasurement MeasureAssembly(const std::filesystem::path& scene, bool plan, double time_limit_s,
                                    std::uint64_t seed) {
  AssemblyMeasurement m;
  int fds[2];
  if (pipe(fds) != 0) return m;
  std::fflush(nullptr);
  const auto began = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    AssemblyMeasurement child;
    try {
      Run(scene, plan, time_limit_s, seed, child);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "nudge-bench load: %s: %s\n", scene.c_str(), e.what());
    }
    const bool sent = write(fds[1], &child, sizeof child) == static_cast<ssize_t>(sizeof child);
    _exit(sent && child.ok ? 0 : 3);
  }
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    return m;
  }
  AssemblyMeasurement got;
  const bool read_all = read(fds[0], &got, sizeof got) == static_cast<ssize_t>(sizeof got);
  close(fds[0]);
  int status = 0;
  struct rusage usage {};
  if (wait4(pid, &status, 0, &usage) != pid || !read_all || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return m;
  got.total_s = Since(began);
  got.peak_rss_kb = usage.ru_maxrss;
  got.total_cpu_s = Seconds(usage.ru_utime) + Seconds(usage.ru_stime);  // its waited children too
  return got;
}

}  // namespace nudge::bench

#include "tools/nudge/plan_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/util/input_error.h"
#include "core/analysis/least_displacement.h"
#include "core/analysis/motion_limits.h"
#include "core/analysis/size_mismatch.h"
#include "core/report/output_folder.h"
#include "core/path/path_csv.h"
#include "core/solve/part_necessity.h"
#include "core/analysis/plan_report.h"
#include "core/plan/planner.h"
#include "core/report/report_folder.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"
#include "render/gltf_export.h"
#include "render/plan_pictures.h"
#include "tools/nudge/exit_codes.h"
#include "tools/nudge/interrupt.h"
#include "tools/nudge/progress_line.h"
#include "tools/nudge/text_format.h"
#include "core/util/number_format.h"

namespace nudge::cli {
namespace {

namespace fs = std::filesystem;

int ExitCodeOf(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return kExitOk;
    case PlanStatus::kInvalidStart:
    case PlanStatus::kInvalidGoal: return kExitInvalidStartGoal;
    case PlanStatus::kInterrupted: return kExitInterrupted;
    case PlanStatus::kTimeout:
    case PlanStatus::kNodeLimit:
    case PlanStatus::kUnverified: break;
  }
  return kExitNotSolved;
}

std::string Seconds(double s) { return FormatSeconds(s, 2); }

/// Three significant digits: the displacement is known to about the resolution.
std::string Length(double v) { return FormatSignificant(v, 3); }

std::string UnitsLabel(Units units) {
  return units == Units::kUnspecified ? "units" : UnitsName(units);
}

/// The quick least displacement of a solved path (bounded to a tenth of the time limit,
/// or a second without one, within the run's deadline: the pictures keep their time), or
/// the diagnosis of a search that found none (core/analysis/least_displacement.h, core/analysis/failure_diagnosis.h).
void AddQuickAnalyses(const Scene& scene, const PlannerOptions& options, CollisionChecker& checker,
                      const StopSignal& run_stop, PlanStages& stages, ProgressLine& progress) {
  if (run_stop.Interrupted()) return;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  const double resolution = options.resolution.value_or(DefaultResolution(scene));
  const PlanStatus status = ReportStatus(stages);
  if (status == PlanStatus::kSolved) {
    progress.Show("quick least displacement");
    const double fine = stages.postprocess ? stages.postprocess->verification_resolution : resolution;
    const LeastDisplacement least =
        FindLeastDisplacements(checker, space, ReportedPath(stages), resolution, fine > 0.0 ? fine : resolution,
                               run_stop.Within(options.time_limit_s > 0.0 ? 0.1 * options.time_limit_s : 1.0));
    stages.least_displacement = least.caps;
  } else if ((status == PlanStatus::kTimeout || status == PlanStatus::kNodeLimit) && stages.search.closest) {
    const StopSignal callers_stop = checker.Stop();
    checker.SetStop(StopSignal());  // one motion check: the answer of a run that is over
    stages.diagnosis = DiagnoseFailure(scene, space, checker, *stages.search.closest,
                                       stages.search.closest_distance, resolution);
    checker.SetStop(callers_stop);
  }
}

void PrintSummary(const PlanReport& r, const fs::path& dir, std::ostream& out) {
  const auto in_units = [&r](const std::string& number) { return WithUnits(number, r.units); };
  const PlanCounters& c = r.counters;
  auto count = [](std::uint64_t n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
  };
  const std::string search = count(c.iterations, "iteration") + ", " + count(c.nodes, "node");
  const double post_s = r.postprocess ? r.postprocess->time_s : 0.0;
  bool told = false;  // the message is said on the status line
  switch (r.status) {
    case PlanStatus::kSolved:
      out << "solved in " << Seconds(r.total_time_s) << " (search " << Seconds(c.time_s) << ": "
          << search << "; post-processing " << Seconds(post_s) << ")\n";
      break;
    case PlanStatus::kUnverified:
      out << "not solved: the search found a path in " << Seconds(c.time_s) << " (" << search
          << "), but " << r.message << "\n";
      told = true;
      break;
    case PlanStatus::kTimeout:
    case PlanStatus::kNodeLimit:
      out << "not solved within the limits (" << Seconds(c.time_s) << ", " << search << ")\n";
      break;
    case PlanStatus::kInterrupted:
      out << "interrupted after " << Seconds(r.total_time_s) << " (" << search << ")\n";
      break;
    case PlanStatus::kInvalidStart:
    case PlanStatus::kInvalidGoal:
      out << (r.status == PlanStatus::kInvalidStart ? "invalid start" : "invalid goal") << ": " << r.message
          << "\n";
      told = true;
      break;
  }
  // Where the time limit or a signal stopped the run (before the search, or a later step).
  if (!told && !r.message.empty()) out << "  " << r.message << "\n";
  if (r.diagnosis)
    for (const std::string& line : DescribeDiagnosis(*r.diagnosis, r.units)) out << "  " << line << "\n";
  if (!r.path.empty()) {
    // What this path moved (at most the play), never what a part must move: another path
    // may need less (issue 22).
    TextTable table({"part", "this path moved", "play", "needs at least"});
    bool any_least = false;
    for (std::size_t q = 0; q < r.parts.size(); ++q) {
      const PartDisplacement& d = r.parts[q];
      std::string what = d.moved ? in_units(Length(d.max_displacement)) + " towards " +
                                       DescribeDirection(d.displacement_at_max)
                                 : "did not move";
      if (d.below_resolution)
        what += " (below the resolution " + in_units(Length(r.planner.resolution.value_or(0.0))) + ")";
      // A pointer, not a std::optional<double> copy: GCC 12 warned falsely that the copy's
      // value may be used uninitialized.
      const double* least = q < r.least_displacement.size() && r.least_displacement[q]
                                ? &*r.least_displacement[q]
                                : nullptr;
      any_least = any_least || (least != nullptr && d.moved);
      table.AddRow({d.name, what, in_units(FormatNumber(d.play)),
                    least != nullptr && d.moved ? in_units(Length(*least)) : "-"});
    }
    if (!r.parts.empty()) {
      table.Print(out, "  ");
      out << "  (this path's displacements, at most the play"
          << (any_least ? "; \"needs at least\": the least this path's robot motion passes with, an upper "
                          "bound on the least play"
                        : "")
          << "; run `nudge min-play` for the least play)\n";
    }
    if (r.parts.empty()) out << "  (no active parts)\n";
    if (r.removal && r.removal->reached && r.path.size() == 1)
      out << "  the start is in the removal region already: a zero-length path, nothing to move\n";
    else if (r.removal && r.removal->reached)
      out << "  the robot came out at " << FormatPose(*r.removal->reached) << " (removal goal)\n";
  }
  if (r.penetration) {
    for (const PartPenetration& p : r.penetration->parts) {
      if (p.max_upper <= 0.0) continue;
      std::string depth = Length(p.max_lower);
      if (p.max_upper - p.max_lower > 1e-9 * std::max(1.0, p.max_upper)) depth += " to " + Length(p.max_upper);
      out << "  penetration depth of " << p.name << " at its own pose: " << in_units(depth) << " (the path used "
          << in_units(Length(p.used_displacement)) << " there; "
          << (p.bound_holds ? "depth <= used <= play holds" : "BOUND VIOLATED: depth > used or used > play")
          << ")\n";
    }
  }
  for (std::size_t q = 0; q < r.necessity.size() && q < r.parts.size(); ++q) {
    if (!r.necessity[q]) continue;
    const PartNecessity& n = *r.necessity[q];
    out << "  " << r.parts[q].name << (n.needed ? " is needed" : " is not needed") << ": fixed in place, "
        << n.successes << " of " << n.trials << " trials found a path (" << Seconds(n.time_s) << ")\n";
  }
  out << "report: " << (dir / "report.json").string() << ", path: " << (dir / "path.csv").string()
      << " (" << r.path.size() << " configurations)\n";
  if (!r.path_glb_missing.empty())
    out << "  no path.glb: " << r.path_glb_missing << " (`nudge export " << (dir / "report.json").string()
        << " --format glb -o FILE` writes it)\n";
}

}  // namespace

void PlanCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand(
      "plan",
      "Plan a path in which the active parts get out of the way; write DIR/report.json and "
      "DIR/path.csv and say which parts had to move, how far and where");
  scene_.AddTo(*command_);
  command_->add_option("-o,--output", output_dir_, "Folder for report.json and path.csv (created)")
      ->type_name("DIR")
      ->required();
  planner_.AddTo(*command_);
  command_->add_flag("--no-pictures", no_pictures_,
                     "Do not render the PNG pictures, the chart and report.html");
  command_->add_flag("--no-penetration-depth", no_penetration_depth_,
                     "Skip the penetration-depth post-pass (exact depth of the robot into each "
                     "active part at its own pose along the path; parts[].penetration_depth is "
                     "then null)");
  command_->add_flag("--needed", needed_,
                     "Also test which parts must move: each active part fixed (play 0) with the "
                     "others kept, --trials searches with the planner's limits each "
                     "(parts[].needed; null without this flag)");
  command_->add_option("--trials", trials_, "Trials per part of the --needed test")
      ->check(CLI::Range(1, 1000))
      ->default_val(3);
  command_->footer(
      "Exit codes: 0 solved, 1 not solved (limits reached, or the path failed re-verification), "
      "2 bad input, 3 invalid start or goal, 130 interrupted (Ctrl-C or SIGTERM: the report is "
      "still written; during the pictures, those drawn are kept).");
}

int PlanCommand::Run() const {
  const auto began = std::chrono::steady_clock::now();
  // First, so that an early Ctrl-C still ends in a report rather than a dead process.
  InterruptHandlers interrupt;
  // --time-limit is the whole command's: reading the scene, building the collision
  // structures, the search, the post-processing, the penetration pass and --needed's
  // trials all end at one deadline counted from here. Before the scene is read only a
  // --time-limit given on the command line is known.
  const CLI::Option* limit_flag = command_->get_option("--time-limit");
  const double given_limit =
      limit_flag != nullptr && limit_flag->count() > 0 ? planner_.Apply(PlannerOptions{}).time_limit_s : 0.0;
  const StopSignal loading_stop = StopSignal::After(given_limit, &interrupt.Flag());

  // The folder is this run's from when it is prepared to the end, and none of the files it
  // will write is a user's (core/report/output_folder.h, core/report/report_folder.h):
  // checked before the search, and before a report of a run stopped while reading the scene.
  const fs::path dir(output_dir_);
  std::optional<OutputFolder> held;
  std::optional<ReportFolder> folder;
  const auto prepare_output = [&](const Scene* scene_for_pictures) {
    try {
      held.emplace(dir);
      folder.emplace(dir);
      std::vector<std::string> names = {"report.json", "path.csv", "path.glb"};
      if (scene_for_pictures != nullptr)
        for (const std::string& name : render::PlanReportPageFileNames(*scene_for_pictures))
          names.push_back(name);
      folder->Claim(names);
    } catch (const InputError& e) {
      std::cerr << "nudge plan: " << e.what() << "\n";
      return false;
    }
    if (!held->Warning().empty()) std::cerr << "nudge plan: warning: " << held->Warning() << "\n";
    return true;
  };

  Scene scene;
  try {
    scene = scene_.Load(loading_stop);
  } catch (const InputError& e) {
    std::cerr << "nudge plan: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const StopRequested& e) {
    // Nothing to plan: the report says how far the command got.
    if (!prepare_output(nullptr)) return kExitBadInput;
    PlanReport report;
    report.nudge_version = NUDGE_VERSION;
    report.status = e.Status();
    report.message = e.Status() == PlanStatus::kInterrupted ? "interrupted while reading the scene"
                                                            : "the time limit ran out while reading the scene";
    report.planner = planner_.Apply(PlannerOptions{});
    report.collision_backend = collision::ToString(planner_.Backend());
    return Finish(report, *folder, dir, scene, began, loading_stop, /*pictures_wanted=*/false);
  }
  PlannerOptions options = planner_.Apply(scene.planner);
  // Said before the search, not only in report.json: a slowdown or a unit slip.
  if (const std::string note = ActiveResolutionNote(scene, options,
                                                    OriginOfResolution(scene, options, planner_.ResolutionGiven()));
      !note.empty())
    std::cerr << "nudge plan: note: " << note << "\n";
  if (const std::string warning = SizeMismatchWarning(scene); !warning.empty())
    std::cerr << "nudge plan: warning: " << warning << "\n";
  try {
    options.resolution = CheckedResolution(scene, options, planner_.ResolutionGiven());
  } catch (const InputError& e) {
    std::cerr << "nudge plan: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!options.range) options.range = DefaultRange(scene);
  if (!prepare_output(no_pictures_ ? nullptr : &scene)) return kExitBadInput;
  // Now with the scene's own time limit when none was given, still from the start.
  const StopSignal run_stop = StopSignal::After(options.time_limit_s, &interrupt.Flag(), began);

  const collision::Backend backend = planner_.Backend();
  CheckerOptions checker_options;
  checker_options.stop = run_stop;
  std::unique_ptr<CollisionChecker> checker;
  try {
    checker = collision::MakeChecker(scene, backend, checker_options);
  } catch (const StopRequested& e) {
    PlanResult stopped;
    stopped.status = e.Status();
    stopped.message = e.Status() == PlanStatus::kInterrupted
                          ? "interrupted while building the collision structures"
                          : "the time limit ran out while building the collision structures";
    stopped.seed = options.seed;
    PlanReport report = MakePlanReport(scene, options, collision::ToString(backend), PlanStages{stopped});
    return Finish(report, *folder, dir, scene, began, run_stop, /*pictures_wanted=*/false);
  }
  // The search and its post-processing end a tenth of the limit (at most 3 s) before it (the
  // depth pass keeps the whole limit): what a designer needs after
  // a failed search, its diagnosis with the close-up of where it came closest, and path.glb,
  // or the pictures of a path found late, are made in that time, never after the limit.
  const double report_reserve_s = options.time_limit_s > 0.0 ? std::min(0.1 * options.time_limit_s, 3.0) : 0.0;
  const StopSignal search_stop =
      StopSignal::After(options.time_limit_s - report_reserve_s, &interrupt.Flag(), began);
  const StopCondition stop_condition(search_stop, options.max_iterations);
  ProgressLine progress(isatty(STDERR_FILENO) == 1, UnitsLabel(scene.units));
  ProgressCallback on_progress;
  if (progress.Enabled()) on_progress = [&progress](const PlanProgress& p) { progress.Update(p); };

  std::unique_ptr<PenetrationDepthAnalyser> analyser;
  SolveSettings solve;
  solve.depth_pass = no_penetration_depth_ ? DepthPass::kOff : DepthPass::kReportedPath;
  solve.analyser = [&]() -> PenetrationDepthAnalyser* {
    try {
      if (!analyser) analyser = collision::MakePenetrationAnalyser(scene, *checker);
    } catch (const StopRequested&) {
      return nullptr;  // SolveAndAnalyse then tells the pass was stopped
    }
    return analyser.get();
  };
  solve.on_progress = on_progress;
  solve.on_step = [&progress](const std::string& step) { progress.Show(step); };
  PlanStages stages = SolveAndAnalyse(scene, options, *checker, stop_condition, solve);
  AddQuickAnalyses(scene, options, *checker, run_stop, stages, progress);
  if (needed_ && ReportStatus(stages) == PlanStatus::kSolved && !run_stop.Interrupted()) {
    LevelSettings level;
    level.trials = trials_;
    level.trial_time_s = options.time_limit_s;
    level.trial_iterations = options.max_iterations;
    level.stop = run_stop;  // one budget with the search above
    const CheckerFactory factory = [backend, run_stop](const Scene& s) {
      CheckerOptions o;
      o.stop = run_stop;
      return collision::MakeChecker(s, backend, o);
    };
    const std::vector<std::string> names = ActivePartNames(scene);
    stages.necessity.assign(names.size(), std::nullopt);
    for (std::size_t q = 0; q < names.size() && !run_stop.Stopped(); ++q) {
      progress.Show("necessity test: " + names[q] + " fixed");
      PartNecessity verdict;
      try {
        verdict = TestNecessity(scene, q, options, factory, level, static_cast<std::uint64_t>(0x100 + q) << 16);
      } catch (const InputError& e) {  // a level's resolution check (core/solve/play_level.h)
        std::cerr << "nudge plan: " << e.what() << "\n";
        return kExitBadInput;
      }
      if (verdict.Complete()) stages.necessity[q] = verdict;
    }
    // The path stays solved when the deadline ended the test; the verdicts not reached
    // stay null.
    stages.necessity_interrupted = run_stop.Interrupted();
    stages.necessity_timed_out =
        !stages.necessity_interrupted && run_stop.DeadlinePassed() &&
        std::any_of(stages.necessity.begin(), stages.necessity.end(), [](const auto& v) { return !v; });
  }
  progress.Clear();
  PlanReport report = MakePlanReport(scene, options, checker->BackendName(), std::move(stages));
  return Finish(report, *folder, dir, scene, began, run_stop, !no_pictures_);
}

int PlanCommand::Finish(PlanReport& report, ReportFolder& folder, const std::filesystem::path& dir,
                        const Scene& scene, std::chrono::steady_clock::time_point began, const StopSignal& stop,
                        bool pictures_wanted) const {
  report.scene_file = scene_.scene_file;
  report.total_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  // The scene and the path in 3D (render/gltf_export.h), when the scene was read and the
  // stop is not reached before it is complete: like a picture, nothing is built after the
  // time limit or an interrupt (a scene with a million-triangle part takes seconds), and
  // report.json and the summary say why there is none (docs/report-format.md).
  std::optional<std::string> glb;
  if (scene.robot.mesh.Empty()) {
    report.path_glb_missing = "the scene was not read";
  } else {
    render::GltfExportOptions export_options;
    export_options.stop = stop;
    try {
      glb = render::PathGlb(scene, report.path, report.planner.interpolation, export_options);
    } catch (const StopRequested& e) {
      report.path_glb_missing = e.Status() == PlanStatus::kInterrupted
                                    ? "the run was interrupted before it was written"
                                    : "the time limit ran out before it was written";
    }
  }
  try {
    folder.Stage("report.json", ReportJsonText(report));
    folder.Stage("path.csv", PathCsv(report.path, report.part_names));
    if (glb) folder.Stage("path.glb", *glb);
    folder.Commit();
  } catch (const fs::filesystem_error& e) {
    std::cerr << "nudge plan: cannot write the report: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InputError& e) {  // a user's file appeared under a report file's name
    std::cerr << "nudge plan: cannot write the report: " << e.what() << "\n";
    return kExitBadInput;
  }
  PrintSummary(report, dir, std::cout);
  if (pictures_wanted && !stop.Interrupted()) {
    // The report is complete without them; a failure to render is said, not fatal.
    try {
      render::PlanPictureOptions pictures;
      pictures.before_write = [&folder](const fs::path& file) { folder.Record({file}); };
      pictures.stop = stop;  // no picture is started after it
      bool cut = false;
      pictures.stopped_early = &cut;
      if (glb) pictures.path_glb = &*glb;
      const auto files = render::WritePlanReportPage(scene, report, dir, pictures);
      std::cout << "pictures: " << files.size() << " files"
                << (!cut                ? ""
                    : stop.Interrupted() ? " (interrupted: the rest not drawn)"
                                       : " (the time limit ran out: the rest not drawn)")
                << ", page: " << (dir / "report.html").string() << "\n";
    } catch (const std::exception& e) {
      std::cerr << "nudge plan: pictures not written: " << e.what() << "\n";
    }
  }
  // A signal while the pictures were drawn: report.json is complete with its status, the
  // exit code still says the run was interrupted.
  return stop.Interrupted() ? kExitInterrupted : ExitCodeOf(report.status);
}

}  // namespace nudge::cli

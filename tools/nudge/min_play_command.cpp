#include "tools/nudge/min_play_command.h"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/analysis/motion_limits.h"
#include "core/solve/min_play_status.h"
#include "core/solve/min_play_search.h"
#include "core/report/output_folder.h"
#include "core/path/path_csv.h"
#include "core/analysis/plan_report.h"
#include "core/plan/planner.h"
#include "core/report/report_folder.h"
#include "core/report/report_html.h"
#include "core/util/number_format.h"
#include "tools/nudge/exit_codes.h"
#include "tools/nudge/interrupt.h"
#include "tools/nudge/min_play_progress.h"
#include "tools/nudge/progress_line.h"
#include "tools/nudge/text_format.h"
#include "core/util/json_values.h"
#include "render/gltf_export.h"
#include "render/min_play_pictures.h"

namespace nudge::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The whole run's limit without --time-limit: the budget goes where it matters (the
/// necessity tests, then each needed part's bisection, each part its share of the time
/// left), so a run ends with a bracket and a verdict per part.
constexpr double kDefaultTimeLimitS = 30.0;


std::string PathFileOf(const std::string& part) {
  std::string safe;
  for (char c : part) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return "path-" + safe + ".csv";
}

json ReportJson(const Scene& scene, const std::string& scene_file, const PlannerOptions& options,
                const std::string& backend, const MinPlayResult& r, const MinPlaySettings& settings,
                bool trial_time_adaptive) {
  PlanReport shell;
  shell.planner = options;
  json j;
  j["nudge_version"] = NUDGE_VERSION;
  j["command"] = "min-play";
  j["status"] = ToString(StatusOf(r));
  j["scene"] = {{"file", scene_file},
                {"name", scene.name},
                {"units", scene.units == Units::kUnspecified ? "unspecified" : UnitsName(scene.units)}};
  j["collision_backend"] = backend;
  j["seed"] = r.run_seed;
  j["settings"] = {{"trials", settings.level.trials},
                   {"precision", settings.precision},
                   {"precision_floor", settings.precision_floor},
                   {"trial_time_s", r.trial_time_s},
                   {"trial_time_adaptive", trial_time_adaptive},
                   {"trial_iterations", OrNull(r.trial_iterations)},
                   {"time_limit_s", settings.time_limit_s > 0.0 ? json(settings.time_limit_s) : json(nullptr)},
                   {"local_optimisation", settings.local_optimisation},
                   {"planner", ToJson(shell)["planner"]}};
  j["note"] = FailureDisclaimer(r, settings);
  if (r.common) {
    json c = ToJson(*r.common);
    json plays = json::array();
    if (r.common->min_play)
      for (double p : r.plays) plays.push_back(p * *r.common->min_play);
    c["plays_at_min"] = plays;
    c["path_file"] = r.common->best_path.empty() ? json(nullptr) : json("path.csv");
    j["common"] = c;
  } else {
    j["common"] = nullptr;
  }
  json parts = json::array();
  for (std::size_t q = 0; q < r.part_names.size(); ++q) {
    json p;
    p["name"] = r.part_names[q];
    p["play"] = r.plays[q];
    const PlaySearch* s = q < r.parts.size() ? &r.parts[q] : nullptr;
    p["min_play"] = s ? OrNull(s->min_play) : json(nullptr);
    p["largest_failed"] = s ? OrNull(s->largest_failed) : json(nullptr);
    const bool verdict = s && s->necessity && s->necessity->Complete();
    p["needed"] = verdict ? json(s->necessity->needed ? "needed" : "not_needed") : json(nullptr);
    p["necessity"] = verdict ? ToJson(*s->necessity) : json(nullptr);
    p["best_source"] = s && !s->best_source.empty() ? json(s->best_source) : json(nullptr);
    // The displacement the part's best path needed, and whether it moved there.
    json displacement = nullptr;
    if (s && !s->best_path.empty()) {
      const int index = s->best_scene.FindPart(r.part_names[q]);
      for (const PartDisplacement& d : s->displacements)
        if (index >= 0 && d.part_index == static_cast<std::size_t>(index))
          displacement = {{"max_displacement", d.max_displacement},
                          {"displacement_at_max", Vector3Json(d.displacement_at_max)},
                          {"direction_text", DescribeDirection(d.displacement_at_max)}};
    }
    p["displacement"] = displacement;
    // moved: as nudge plan says it, on the common search's best path.
    json moved = nullptr;
    if (r.common && !r.common->best_path.empty() && q < r.common->displacements.size())
      moved = r.common->displacements[q].moved;
    p["moved"] = moved;
    p["path_file"] = s && !s->best_path.empty() ? json(PathFileOf(r.part_names[q])) : json(nullptr);
    p["search"] = s ? ToJson(*s) : json(nullptr);
    parts.push_back(p);
  }
  j["parts"] = parts;
  j["out_of_time"] = r.out_of_time;
  j["interrupted"] = r.interrupted;
  j["time_s"] = r.time_s;
  return j;
}

std::vector<std::string> NamesOf(const Scene& scene) { return ActivePartNames(scene); }

}  // namespace

void MinPlayCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand(
      "min-play",
      "Find the smallest play with which a path exists (common scale, then per part) and which "
      "parts must move at all; write DIR/report.json, DIR/path.csv and DIR/report.html");
  scene_.AddTo(*command_);
  command_->add_option("-o,--output", output_dir_, "Folder for the report and paths (created)")
      ->type_name("DIR")
      ->required();
  planner_.AddTo(*command_);
  command_->add_option("--trials", trials_, "Planner trials per play level (seeds derived from --seed)")
      ->check(CLI::Range(1, 1000))
      ->default_val(3);
  command_->add_option("--precision", precision_,
                       "Stop the bisection when the bracket is below this fraction of the "
                       "smallest play that succeeded (at least a hundredth of the planner's resolution)")
      ->check(CLI::Range(1e-6, 1.0))
      ->default_val(0.02);
  command_->add_option("--trial-time", trial_time_s_,
                       "Search time per trial in seconds (default: adaptive, 20x the slowest "
                       "successful search at the scene's plays, 0.5 s to the scene's time limit, "
                       "and 20x its iterations, at least 2000, unless --max-iterations is given)")
      ->check(CLI::PositiveNumber);
  command_->add_flag("--no-local-optimisation", no_local_,
                     "Use the planner's paths only (no local optimisation of the paths found)");
  command_->footer(
      "Here --time-limit is the limit of the whole run (default 30 s; 0: none), --trial-time that "
      "of one search; when it ends the run, every part still gets the bracket found so far. Exit codes: 0 every part got a minimal play, 1 not for every part (or the "
      "time limit ended the run), 2 bad input, 130 interrupted (the report is still written).");
}

int MinPlayCommand::Run() const {
  const auto began = std::chrono::steady_clock::now();
  InterruptHandlers interrupt;
  // --time-limit is the whole run's, from here: reading the scene, building the checkers
  // and the depth analyser, every phase and level (one budget shared by all trials).
  const CLI::Option* total = command_->get_option("--time-limit");
  // Default kDefaultTimeLimitS; --time-limit 0: none.
  const double total_limit =
      total != nullptr && total->count() > 0 ? planner_.Apply(PlannerOptions{}).time_limit_s : kDefaultTimeLimitS;
  const StopSignal run_stop = StopSignal::After(total_limit, &interrupt.Flag(), began);
  Scene scene;
  bool loaded = true;
  try {
    scene = scene_.Load(run_stop);
  } catch (const InputError& e) {
    std::cerr << "nudge min-play: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const StopRequested&) {
    loaded = false;  // the report says so: no search ran
  }
  PlannerOptions options = planner_.Apply(scene.planner);
  options.time_limit_s = scene.planner.time_limit_s;  // the cap of one trial
  if (loaded) {
    try {
      // The levels' plays are at most the scene's, so no level's motions are longer.
      options.resolution = CheckedResolution(scene, options, planner_.ResolutionGiven());
    } catch (const InputError& e) {
      std::cerr << "nudge min-play: " << e.what() << "\n";
      return kExitBadInput;
    }
    if (!options.range) options.range = DefaultRange(scene);
  }

  // The folder is this run's from here to the end, and none of the files it will write is
  // a user's (core/report/output_folder.h, core/report/report_folder.h): checked before the search.
  const fs::path dir(output_dir_);
  std::optional<OutputFolder> held;
  std::optional<ReportFolder> folder;
  try {
    held.emplace(dir);
    folder.emplace(dir);
    std::vector<std::string> names = {"report.json", "path.csv", "path.glb"};
    for (const std::size_t i : scene.ActivePartIndices()) names.push_back(PathFileOf(scene.parts[i].name));
    for (const std::string& name : render::MinPlayReportPageFileNames(scene)) names.push_back(name);
    folder->Claim(names);
  } catch (const InputError& e) {
    std::cerr << "nudge min-play: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!held->Warning().empty()) std::cerr << "nudge min-play: warning: " << held->Warning() << "\n";

  const collision::Backend backend = planner_.Backend();
  const CheckerFactory factory = [backend, run_stop](const Scene& s) {
    CheckerOptions o;
    o.stop = run_stop;
    return collision::MakeChecker(s, backend, o);
  };
  MinPlaySettings settings;
  settings.level.trials = trials_;
  settings.level.trial_time_s = trial_time_s_;
  settings.level.trial_iterations = options.max_iterations;
  settings.level.stop = run_stop;
  settings.precision = precision_;
  // A hundredth of the resolution: the local optimisation's tolerance, below which two
  // answers are not told apart (the resolution itself would stop the bracket far wider
  // than the precision on scenes whose plays are a few resolutions).
  settings.precision_floor = options.resolution.value_or(0.0) / 100.0;
  settings.time_limit_s = total_limit;
  settings.local_optimisation = !no_local_;
  // On a terminal only: where the search is (the search, level, trial, best so far).
  ProgressLine progress(isatty(STDERR_FILENO) == 1, "");
  const std::string units = scene.units == Units::kUnspecified ? "units" : UnitsName(scene.units);
  if (progress.Enabled())
    settings.on_progress = [&progress, &units](const MinPlayProgress& p) {
      progress.Show(FormatMinPlayProgress(p, units));
    };

  MinPlayResult result;
  try {
    if (!loaded) run_stop.ThrowIfStopped();
    std::unique_ptr<CollisionChecker> checker = factory(scene);
    std::unique_ptr<PenetrationDepthAnalyser> analyser = collision::MakePenetrationAnalyser(scene, *checker);
    result = SearchMinimalPlay(scene, options, factory, settings, analyser.get());
  } catch (const InputError& e) {  // a level's resolution check (core/solve/play_level.h)
    std::cerr << "nudge min-play: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const StopRequested& e) {
    // Stopped before the search began: a report with no search in it.
    result.run_seed = options.seed;
    result.plays = ActivePlays(scene);
    result.part_names = NamesOf(scene);
    (e.Status() == PlanStatus::kInterrupted ? result.interrupted : result.out_of_time) = true;
  }
  progress.Clear();
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();  // the command's
  const MinPlayStatus status = StatusOf(result);

  // The witness path in 3D (path.csv's path, render/gltf_export.h), as `nudge plan` builds
  // its own: not once the stop is reached (report.json then says why there is none).
  const PlaySearch* witness = render::MinPlayWitness(result);
  std::optional<std::string> glb;
  std::string glb_missing = witness == nullptr ? "no path was found" : "";
  if (witness != nullptr) {
    render::GltfExportOptions export_options;
    export_options.stop = run_stop;
    try {
      glb = render::PathGlb(witness->best_scene, witness->best_path, options.interpolation, export_options);
    } catch (const StopRequested& e) {
      glb_missing = e.Status() == PlanStatus::kInterrupted ? "the run was interrupted before it was written"
                                                           : "the time limit ran out before it was written";
    }
  }
  ReportPage page = MakeMinPlayPage(scene, result, settings, status, options);
  page.scene_file = scene_.scene_file;
  try {
    json j = ReportJson(scene, scene_.scene_file, options, collision::ToString(backend), result, settings,
                        !(trial_time_s_ > 0.0));
    j["path_glb"] = glb ? json("path.glb") : json(nullptr);
    j["path_glb_missing"] = glb ? json(nullptr) : json(glb_missing);
    folder->Stage("report.json", j.dump(2) + "\n");
    if (result.common && !result.common->best_path.empty())
      folder->Stage("path.csv", PathCsv(result.common->best_path, NamesOf(result.common->best_scene)));
    for (const PlaySearch& s : result.parts)
      if (!s.best_path.empty()) folder->Stage(PathFileOf(s.name), PathCsv(s.best_path, NamesOf(s.best_scene)));
    if (glb) folder->Stage("path.glb", *glb);
    // The page without pictures first, so that a run whose pictures fail or are stopped
    // still has one; the pictures' page below replaces it.
    ReportPage plain = page;
    if (run_stop.Stopped())
      plain.notes.push_back(std::string(run_stop.Interrupted() ? "Interrupted" : "The time limit ran out") +
                            " before the pictures and the 3D view were drawn: `nudge render " + scene_.scene_file +
                            " --report " + (dir / "report.json").string() + " -o FILE.png` draws the witness path.");
    folder->Stage("report.html", ReportHtml(plain));
    folder->Commit();
  } catch (const fs::filesystem_error& e) {
    std::cerr << "nudge min-play: cannot write the report: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "nudge min-play: cannot write the report: " << e.what() << "\n";
    return kExitBadInput;
  }

  // The pictures and the 3D view of the witness (render/min_play_pictures.h), within the
  // same stop: none is started after it. A failure to render is said, not fatal.
  std::string pictures_line;
  if (!run_stop.Stopped()) {
    try {
      render::PlanPictureOptions pictures;
      pictures.before_write = [&folder](const fs::path& file) { folder->Record({file}); };
      pictures.stop = run_stop;
      bool cut = false;
      pictures.stopped_early = &cut;
      if (glb) pictures.path_glb = &*glb;
      const auto files =
          render::WriteMinPlayReportPage(scene, result, options.interpolation, page, dir, pictures);
      pictures_line = "pictures: " + std::to_string(files.size()) + " files" +
                      (!cut                     ? ""
                       : run_stop.Interrupted() ? " (interrupted: the rest not drawn)"
                                                : " (the time limit ran out: the rest not drawn)");
    } catch (const std::exception& e) {
      std::cerr << "nudge min-play: pictures not written: " << e.what() << "\n";
    }
  }
  std::cout << "min-play " << ToString(status) << " in " << FormatSeconds(result.time_s, 2) << "\n";
  if (result.common) {
    std::cout << "  common play scale: ";
    if (result.common->min_play)
      std::cout << FormatLength(*result.common->min_play) << " (from " << result.common->best_source << ")";
    else
      std::cout << "none found";
    std::cout << ", largest failed " << (result.common->largest_failed ? FormatLength(*result.common->largest_failed) : "none")
              << "\n";
  }
  // The smallest play with a path is an upper bound on the minimal play; "(bracket open)"
  // when the bisection did not close the bracket to the precision.
  TextTable table({"part", "path found at", "largest failed", "needed", "play", "best from"});
  bool all = !result.parts.empty() || result.part_names.empty();
  for (std::size_t q = 0; q < result.parts.size(); ++q) {
    const PlaySearch& s = result.parts[q];
    all = all && s.min_play.has_value();
    const std::string needed = s.necessity && s.necessity->Complete()
                                   ? (s.necessity->needed ? "needed" : "not needed")
                                   : "-";
    const std::string found =
        s.min_play ? WithUnits(FormatLength(*s.min_play), scene.units) + (s.converged ? "" : " (bracket open)") : "none";
    table.AddRow({s.name, found,
                  s.largest_failed ? WithUnits(FormatLength(*s.largest_failed), scene.units) : "-", needed,
                  WithUnits(FormatNumber(result.plays[q]), scene.units), s.best_source.empty() ? "-" : s.best_source});
  }
  if (!result.parts.empty()) table.Print(std::cout, "  ");
  std::cout << "  " << FailureDisclaimer(result, settings) << "\n";
  std::cout << "report: " << (dir / "report.json").string() << ", page: " << (dir / "report.html").string() << "\n";
  if (!pictures_line.empty()) std::cout << pictures_line << "\n";
  if (!glb) std::cout << "  no path.glb: " << glb_missing << "\n";
  if (status == MinPlayStatus::kInterrupted) return kExitInterrupted;
  return all && status == MinPlayStatus::kComplete ? kExitOk : kExitNotSolved;
}

}  // namespace nudge::cli

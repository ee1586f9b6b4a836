#include "tools/nudge/study_command.h"

#include <filesystem>
#include <iostream>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/report/output_folder.h"
#include "core/plan/planner_variants.h"
#include "core/study/study_directory.h"
#include "core/study/study_session.h"
#include "core/study/study_trial.h"
#include "tools/nudge/exit_codes.h"
#include "tools/nudge/interrupt.h"
#include "tools/nudge/repeatable_option.h"
#include "tools/nudge/scene_options.h"
#include "tools/nudge/study_charts.h"

namespace nudge::cli {
namespace {

namespace fs = std::filesystem;

CLI::Validator WholeAtLeast(int least) {
  return CLI::Validator(
      [least](std::string& text) -> std::string {
        int v = 0;
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
            !CLI::detail::lexical_cast(text, v) || v < least)
          return "expected a whole number >= " + std::to_string(least) + ", got \"" + text + "\"";
        return {};
      },
      "");
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "nudge study: " << w << "\n";
}

}  // namespace

void StudyCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand(
      "study",
      "Run trials for every play level, planner variant and run index; write DIR/trials.jsonl, "
      "summary.csv, summary.json, table.md (the paper's Table I) and charts. Resumable, shardable");
  command_->add_option("SCENE", scene_file_, "Scene file: YAML scene or OMPL.app .cfg problem");
  cli::OneValuePerUse(
      command_->add_option("--active", active_, "Mark a part active with a play (NAME:PLAY; repeatable)"),
      "NAME:PLAY");
  AddSuspectsOption(*command_, suspects_);
  command_->add_option("--plays", plays_,
                       "Play levels, comma-separated, scene units: each sets every active part's play")
      ->type_name("P1,P2,...");
  command_->add_option("--variants", variants_,
                       "Planner variants, comma-separated: configured (the planner options as given; "
                       "default) or " + PlannerVariantChoices())
      ->type_name("LIST");
  command_->add_option("--runs", runs_, "Trials per play level and variant (default 10)")
      ->type_name("N")
      ->check(WholeAtLeast(1));
  command_->add_option("--jobs", jobs_, "Trials in parallel on this machine (default 1)")
      ->type_name("N")
      ->check(WholeAtLeast(1));
  command_->add_option("--shard", shard_, "Run only shard I of N of the trials (default 1/1)")->type_name("I/N");
  command_->add_option("--ompl-log", ompl_log_, "Also write the trials as an OMPL benchmark log")
      ->type_name("FILE");
  command_->add_option("-o,--output", output_dir_, "Study folder (created; rerun into it to resume)")
      ->type_name("DIR");
  command_->add_flag("--quiet", quiet_, "No line per finished trial on stderr");
  command_->add_flag("--no-charts", no_charts_, "Do not render the PNG charts");
  planner_.AddTo(*command_);
  command_->footer(
      "Exit codes: 0 done, 2 bad input (the option is named), 130 interrupted (complete trials kept; "
      "rerun with the same arguments to resume).");

  merge_ = command_->add_subcommand("merge", "Merge the folders of a sharded study into one");
  merge_->add_option("DIR", merge_dirs_, "Study folders (shards of one study)")->required()->expected(1, -1);
  merge_->add_option("-o,--output", merge_output_, "Merged study folder (created)")->type_name("DIR")->required();
  merge_->add_option("--ompl-log", merge_ompl_log_, "Also write the merged trials as an OMPL benchmark log")
      ->type_name("FILE");
  merge_->add_flag("--no-charts", merge_no_charts_, "Do not render the PNG charts");
}

int StudyCommand::Run() const {
  if (merge_ != nullptr && merge_->parsed()) return RunMerge();
  return RunStudyCommand();
}

int StudyCommand::RunStudyCommand() const {
  InterruptHandlers interrupt;
  StudySpec spec;
  Scene scene;
  try {
    if (scene_file_.empty())
      throw InputError("command line", std::nullopt, "SCENE", "a scene file is required");
    if (output_dir_.empty()) throw InputError("command line", std::nullopt, "-o", "an output folder is required");
    if (plays_.empty())
      throw InputError("command line", std::nullopt, "--plays", "required: the play levels, e.g. --plays 3,2,1.5");
    spec.grid.plays = ParsePlayList(plays_, "--plays");
    spec.grid.variants = ParseNameList(variants_, "--variants");
    for (const std::string& v : spec.grid.variants)
      if (!IsStudyVariant(v))
        throw InputError("command line", std::nullopt, "--variants",
                         "unknown variant \"" + v + "\" (choices: configured " + PlannerVariantChoices() + ")");
    const std::optional<Shard> shard = ParseShard(shard_);
    if (!shard)
      throw InputError("command line", std::nullopt, "--shard",
                       "expected I/N with 1 <= I <= N, got \"" + shard_ + "\"");
    spec.shard = *shard;
    spec.grid.runs = runs_;
    SceneOptions scene_options;
    scene_options.scene_file = scene_file_;
    scene_options.active = active_;
    scene_options.suspects = suspects_;
    scene = scene_options.Load();
  } catch (const InputError& e) {
    std::cerr << "nudge study: " << e.what() << "\n";
    return kExitBadInput;
  }
  spec.scene_file = scene_file_;
  spec.active = active_;
  spec.suspects = suspects_;
  spec.planner = planner_.Apply(scene.planner);
  spec.grid.seed = spec.planner.seed;
  spec.collision = collision::ToString(planner_.Backend());
  spec.scene_name = scene.name;
  spec.units = UnitsName(scene.units);
  spec.removal = StudyRemovalOf(scene);
  for (const std::size_t i : scene.ActivePartIndices()) spec.parts.push_back({scene.parts[i].name, scene.parts[i].play});
  spec.nudge_version = NUDGE_VERSION;
  spec.jobs = jobs_;
  spec.ompl_log = ompl_log_;
  if (spec.parts.empty())
    std::cerr << "nudge study: note: the scene has no active parts, so the play levels change nothing\n";
  try {
    CheckTrialResolutions(scene, spec.planner, spec.grid.plays, spec.grid.variants, planner_.ResolutionGiven());
  } catch (const InputError& e) {
    std::cerr << "nudge study: " << e.what() << "\n";
    return kExitBadInput;
  }

  const collision::Backend backend_kind = planner_.Backend();
  StudyBackend backend;
  backend.make_checker = [backend_kind](const Scene& s) { return collision::MakeChecker(s, backend_kind); };
  backend.make_analyser = [](const Scene& s, const CollisionChecker& checker) {
    return collision::MakePenetrationAnalyser(s, checker);
  };
  StudySessionOptions options;
  options.dir = output_dir_;
  options.jobs = jobs_;
  options.stop = StopSignal(&interrupt.Flag(), std::nullopt);
  options.progress = quiet_ ? nullptr : &std::cerr;
  if (!no_charts_) options.charts = &WriteStudyCharts;

  StudySessionResult result;
  try {
    // The folder is this run's (one shard's: each has its own) until it ends.
    const OutputFolder held(output_dir_);
    if (!held.Warning().empty()) std::cerr << "nudge study: warning: " << held.Warning() << "\n";
    result = RunStudy(scene, spec, options, backend);
  } catch (const InputError& e) {
    std::cerr << "nudge study: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const fs::filesystem_error& e) {
    std::cerr << "nudge study: " << e.what() << "\n";
    return kExitBadInput;
  }
  PrintWarnings(result.warnings);
  if (result.dropped_partial_line)
    std::cerr << "nudge study: dropped a partial last line of trials.jsonl (an interrupted write)\n";
  const fs::path dir(output_dir_);
  std::cout << "study " << spec.scene_name << " shard " << ToString(spec.shard) << ": "
            << (result.shard_trials - result.remaining) << " of " << result.shard_trials << " trials done ("
            << result.already_done << " found in " << (dir / kTrialsFile).string() << ", " << result.run.finished
            << " run now)\n";
  std::cout << "table: " << (dir / "table.md").string() << ", summary: " << (dir / "summary.csv").string() << "\n";
  if (result.interrupted) {
    std::cout << "interrupted: " << result.remaining
              << " trials missing; rerun the same command to resume\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

int StudyCommand::RunMerge() const {
  std::vector<fs::path> dirs(merge_dirs_.begin(), merge_dirs_.end());
  std::vector<std::string> warnings;
  MergeResult merged;
  try {
    const OutputFolder held(merge_output_);
    if (!held.Warning().empty()) std::cerr << "nudge study merge: warning: " << held.Warning() << "\n";
    merged = MergeStudyDirs(dirs, merge_output_, merge_no_charts_ ? ChartWriter() : ChartWriter(&WriteStudyCharts),
                            merge_ompl_log_, &warnings);
  } catch (const InputError& e) {
    std::cerr << "nudge study merge: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const fs::filesystem_error& e) {
    std::cerr << "nudge study merge: " << e.what() << "\n";
    return kExitBadInput;
  }
  PrintWarnings(warnings);
  std::cout << "merged " << dirs.size() << " folders: " << merged.trials.size() << " of "
            << TrialCount(merged.spec.grid) << " trials";
  if (merged.missing) std::cout << " (" << merged.missing << " missing: a shard not run or not finished)";
  std::cout << " -> " << (fs::path(merge_output_) / "table.md").string() << "\n";
  return kExitOk;
}

}  // namespace nudge::cli

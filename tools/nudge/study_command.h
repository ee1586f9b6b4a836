#pragma once
// `nudge study SCENE --plays 15,10,7 [--runs 10] [--variants LIST] [--jobs N] [--shard I/N]
//  [--ompl-log FILE] [planner options] -o DIR` and `nudge study merge DIR... -o DIR`.
//
// A study runs, for every play level (which sets every active part's play; the scene's
// own plays are kept in study.json for reference), every variant (core/plan/planner_variants.h,
// or "configured": the scene's planner block and the planner options as given; the
// default) and every run index, one trial (core/study/study_trial.h) with its seed derived from
// (--seed, play, variant, run). Output: core/study/study_directory.h; resumable
// (core/study/study_session.h); --shard runs one shard's trials, `merge` joins shard folders.
//
// Exit codes: 0 done (every trial of the shard in trials.jsonl; merge: written), 2 bad
// input (an option, the scene, a DIR holding another study: the message names the
// option), 130 interrupted by SIGINT or SIGTERM (the complete trials are kept and the
// summaries written from them; rerun to resume).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/nudge/planner_flags.h"

namespace nudge::cli {

class StudyCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const;

 private:
  int RunStudyCommand() const;
  int RunMerge() const;

  CLI::App* command_ = nullptr;
  CLI::App* merge_ = nullptr;
  std::string scene_file_;
  std::vector<std::string> active_;
  std::string suspects_;  ///< --suspects all:PLAY
  std::string plays_;
  std::string variants_ = "configured";
  int runs_ = 10;
  int jobs_ = 1;
  std::string shard_ = "1/1";
  std::string ompl_log_;
  std::string output_dir_;
  bool quiet_ = false;
  bool no_charts_ = false;
  PlannerFlags planner_;

  std::vector<std::string> merge_dirs_;
  std::string merge_output_;
  std::string merge_ompl_log_;
  bool merge_no_charts_ = false;
};

}  // namespace nudge::cli

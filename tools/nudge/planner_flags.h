#pragma once
// Command-line options for the planner settings (PlannerOptions, core/scene/planner_options.h)
// and the collision backend, shared by every subcommand that plans. One option per entry of
// core/scene/planner_option_fields.h, each setting and each enhancement of the paper:
//   --time-limit S, --seed N, --threads N, --resolution L, --range R, --max-iterations N,
//   --max-nodes N,
//   --goal-bias P, --obstacle-weight W, --obstacle-sampler uniform|neighbourhood,
//   --robot-sampler uniform|neighbourhood, --interpolation teleport|linear,
//   --extend standard|manhattan|manhattan-robot, --bidirectional / --no-bidirectional,
//   --[no-]translate-when-blocked, --[no-]goal-connect, --rotation-sampler uniform|aligned,
//   --[no-]push-away (beyond the paper),
//   --naive (the paper's naive augmented RRT), --collision bullet|fcl.
// Precedence: PlannerOptions' defaults < the scene's `planner:` block < --naive (which sets
// the enhancement settings of PlannerOptions::NaiveAugmentedRrt()) < each option given.
// Values are checked while parsing (a bad value is a CLI11 parse error naming the option:
// exit code 2 before anything is read or written).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "collision/make_checker.h"
#include "core/scene/planner_options.h"

namespace nudge::cli {

class PlannerFlags {
 public:
  /// Adds the options to `command`; the object must outlive parsing.
  void AddTo(CLI::App& command);
  /// `base` (the scene's planner settings) with --naive and the given options applied.
  PlannerOptions Apply(const PlannerOptions& base) const;
  collision::Backend Backend() const;
  /// Whether --resolution was given (what set the resolution, for core/analysis/motion_limits.h).
  bool ResolutionGiven() const { return Given(resolution_option_); }

 private:
  static bool Given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

  /// What the command line gave for one PlannerOptionFields() entry (same index): the text
  /// of a value, or a switch's state.
  struct FieldInput {
    std::string text;
    bool on = false;
    CLI::Option* option = nullptr;
  };
  std::vector<FieldInput> fields_;  /// sized once in AddTo: CLI11 holds references into it
  bool naive_ = false;
  std::string collision_ = "bullet";
  CLI::Option* resolution_option_ = nullptr;
};

}  // namespace nudge::cli

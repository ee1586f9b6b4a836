#pragma once
// Command-line options for the planner settings (PlannerOptions, core/scene/planner_options.h)
// and the collision backend, shared by every subcommand that plans. One option per
// setting and per enhancement of the paper:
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

#include <cstdint>
#include <string>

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

  double time_limit_s_ = 0.0;
  std::uint64_t seed_ = 0;
  int threads_ = 1;
  double resolution_ = 0.0;
  double range_ = 0.0;
  std::uint64_t max_iterations_ = 0;
  std::uint64_t max_nodes_ = 0;
  double goal_bias_ = 0.0;
  double obstacle_weight_ = 0.0;
  std::string obstacle_sampler_;
  std::string robot_sampler_;
  std::string interpolation_;
  std::string extend_;
  bool bidirectional_ = false;
  bool translate_ = true;
  bool goal_connect_ = true;
  std::string rotation_sampler_;
  bool push_away_ = true;
  std::string narrow_sampler_;
  bool naive_ = false;
  std::string collision_ = "bullet";

  CLI::Option* time_limit_option_ = nullptr;
  CLI::Option* seed_option_ = nullptr;
  CLI::Option* threads_option_ = nullptr;
  CLI::Option* resolution_option_ = nullptr;
  CLI::Option* range_option_ = nullptr;
  CLI::Option* max_iterations_option_ = nullptr;
  CLI::Option* max_nodes_option_ = nullptr;
  CLI::Option* goal_bias_option_ = nullptr;
  CLI::Option* obstacle_weight_option_ = nullptr;
  CLI::Option* obstacle_sampler_option_ = nullptr;
  CLI::Option* robot_sampler_option_ = nullptr;
  CLI::Option* interpolation_option_ = nullptr;
  CLI::Option* extend_option_ = nullptr;
  CLI::Option* bidirectional_option_ = nullptr;
  CLI::Option* translate_option_ = nullptr;
  CLI::Option* goal_connect_option_ = nullptr;
  CLI::Option* rotation_sampler_option_ = nullptr;
  CLI::Option* push_away_option_ = nullptr;
  CLI::Option* narrow_sampler_option_ = nullptr;
};

}  // namespace nudge::cli

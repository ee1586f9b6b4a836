#include "tools/nudge/planner_flags.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "core/scene/input_ranges.h"

namespace nudge::cli {
namespace {

/// A validator accepting the spellings `parse` knows, naming `choices` otherwise.
template <typename Parse>
CLI::Validator Choice(Parse parse, const std::string& choices) {
  return CLI::Validator(
      [parse, choices](std::string& text) -> std::string {
        return parse(text) ? std::string() : "expected one of " + choices + ", got \"" + text + "\"";
      },
      "");
}

/// A number in [lo, hi], or (lo, hi] when `open_low`, named in the message as `what`. Text
/// that underflows (1e-400: 0 or a denormal) is refused in words, not read as 0.
CLI::Validator NumberIn(double lo, double hi, const std::string& what, bool open_low = false) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        const bool number = CLI::detail::lexical_cast(text, v) && std::isfinite(v);
        if (number && ranges::Underflows(text, v))
          return "expected " + what + ", got \"" + text + "\": a number must be " + ranges::UnderflowText();
        if (!number || v < lo || (open_low && v == lo) || v > hi)
          return "expected " + what + ", got \"" + text + "\"";
        return {};
      },
      "");
}

/// A positive number up to `hi`.
CLI::Validator Positive(double hi) {
  return NumberIn(0.0, hi, "a number > 0 and at most " + ranges::FormatNumber(hi), true);
}

/// A whole number in [least, most] in decimal digits only (no sign: strtoull would wrap
/// "-3" around, and clamps overflow); one beyond 64 bits is out of range, not malformed.
CLI::Validator WholeNumber(std::uint64_t least, std::uint64_t most) {
  return CLI::Validator(
      [least, most](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        const std::string range = "a whole number from " + std::to_string(least) + " to " +
                                  std::to_string(most) +
                                  (most == std::numeric_limits<std::uint64_t>::max() ? " (2^64 - 1)" : "");
        if (digits && (ec == std::errc::result_out_of_range || (ec == std::errc() && v > most)))
          return "\"" + text + "\" is out of range: expected " + range;
        if (!digits || ec != std::errc() || ptr != end || v < least)
          return "expected " + range + ", got \"" + text + "\"";
        return {};
      },
      "");
}

}  // namespace

void PlannerFlags::AddTo(CLI::App& command) {
  time_limit_option_ =
      command.add_option("--time-limit", time_limit_s_,
                         "Stop the search after S seconds (0: no time limit; default: the "
                         "scene's planner.time_limit_s, else 30)")
          ->type_name("S")
          ->check(NumberIn(0.0, ranges::kMaxTimeLimitS,
                           "a number of seconds from 0 to " + ranges::FormatNumber(ranges::kMaxTimeLimitS)));
  seed_option_ = command.add_option("--seed", seed_, "Random seed of the run (default: the scene's, else 1)")
                     ->type_name("N")
                     ->check(WholeNumber(0, ranges::kMaxSeed));
  threads_option_ = command.add_option("--threads", threads_,
                                       "Independent trees in parallel, the first solution wins "
                                       "(seeds derived from --seed; the report names the winner's)")
                        ->type_name("N")
                        ->check(WholeNumber(1, ranges::kMaxThreads));
  resolution_option_ = command.add_option("--resolution", resolution_,
                                          "Largest motion of any robot point between two "
                                          "collision-checked poses, scene units (default: from "
                                          "the scene, see the README)")
                           ->type_name("L")
                           ->check(Positive(ranges::kMaxStepLength));
  range_option_ = command.add_option("--range", range_,
                                     "Longest edge of one extend step, metric units (default: a "
                                     "fifth of the space's extent)")
                      ->type_name("R")
                      ->check(Positive(ranges::kMaxStepLength));
  max_iterations_option_ =
      command.add_option("--max-iterations", max_iterations_, "Stop the search after N iterations")
          ->type_name("N")
          ->check(WholeNumber(1, ranges::kMaxCount));
  max_nodes_option_ =
      command.add_option("--max-nodes", max_nodes_,
                         "Stop the search when its trees hold N nodes (status node_limit, exit "
                         "code 1): bounds memory")
          ->type_name("N")
          ->check(WholeNumber(1, ranges::kMaxCount));
  goal_bias_option_ = command.add_option("--goal-bias", goal_bias_,
                                         "Probability that a shot is the goal (default 0.05)")
                          ->type_name("P")
                          ->check(NumberIn(0.0, 1.0, "a probability from 0 to 1"));
  obstacle_weight_option_ =
      command.add_option("--obstacle-weight", obstacle_weight_,
                         "Weight of the active parts' DOFs in the distance, relative to the "
                         "robot's (default 1e-3; the paper's section III.B)")
          ->type_name("W")
          ->check(NumberIn(ranges::kMinObstacleWeight, ranges::kMaxObstacleWeight,
                           "a number from " + ranges::FormatNumber(ranges::kMinObstacleWeight) + " to " +
                               ranges::FormatNumber(ranges::kMaxObstacleWeight)));
  obstacle_sampler_option_ =
      command.add_option("--obstacle-sampler", obstacle_sampler_,
                         "How active parts' offsets are shot (default uniform, section III.A)")
          ->type_name(ChoicesObstacleSampler())
          ->check(Choice(&ParseObstacleSampler, ChoicesObstacleSampler()));
  robot_sampler_option_ =
      command.add_option("--robot-sampler", robot_sampler_, "How the robot's position is shot (default uniform)")
          ->type_name(ChoicesRobotSampler())
          ->check(Choice(&ParseRobotSampler, ChoicesRobotSampler()));
  interpolation_option_ =
      command.add_option("--interpolation", interpolation_,
                         "Active parts between two configurations: jump at the first step "
                         "(teleport, section III.C) or move linearly (default teleport)")
          ->type_name(ChoicesObstacleInterpolation())
          ->check(Choice(&ParseObstacleInterpolation, ChoicesObstacleInterpolation()));
  extend_option_ = command.add_option("--extend", extend_,
                                      "Extend step: standard RRT, Manhattan-like (Algorithm 1) "
                                      "or with the robot moving along (Algorithm 2, default)")
                       ->type_name(ChoicesExtendKind())
                       ->check(Choice(&ParseExtendKind, ChoicesExtendKind()));
  bidirectional_option_ = command.add_flag("--bidirectional,!--no-bidirectional", bidirectional_,
                                           "Grow a tree from the goal too (default off)");
  translate_option_ =
      command.add_flag("--translate-when-blocked,!--no-translate-when-blocked", translate_,
                       "Manhattan extends: slide the robot at its rotation when a passive part "
                       "stops it (default on; beyond the paper)");
  goal_connect_option_ =
      command.add_flag("--goal-connect,!--no-goal-connect", goal_connect_,
                       "One tree: connect every new node greedily to the goal (default on; "
                       "beyond the paper)");
  rotation_sampler_option_ =
      command.add_option("--rotation-sampler", rotation_sampler_,
                         "How the robot's rotation is shot: uniform over SO(3), or aligned (half "
                         "the shots near the start's or goal's rotation turned by quarter turns "
                         "about the world axes; default aligned; beyond the paper)")
          ->type_name(ChoicesRotationSampler())
          ->check(Choice(&ParseRotationSampler, ChoicesRotationSampler()));
  push_away_option_ =
      command.add_flag("--push-away,!--no-push-away", push_away_,
                       "Manhattan extends: when the drawn offsets do not clear the robot, push "
                       "the touched parts away from it by their whole play (default on; beyond "
                       "the paper)");
  narrow_sampler_option_ =
      command.add_option("--narrow-sampler", narrow_sampler_,
                         "Half the shots' robot poses from a narrow-passage test against the "
                         "passive parts: bridge (between two obstacles), gaussian (near one) or "
                         "off (default bridge; beyond the paper)")
          ->type_name(ChoicesNarrowSampler())
          ->check(Choice(&ParseNarrowSampler, ChoicesNarrowSampler()));
  command.add_flag("--naive", naive_,
                                   "The paper's naive augmented RRT (section II): every "
                                   "enhancement off; options given with it still apply");
  command.add_option("--collision", collision_, "Collision backend (default bullet)")
      ->type_name(collision::ChoicesBackend())
      ->check(Choice(&collision::ParseBackend, collision::ChoicesBackend()));
}

PlannerOptions PlannerFlags::Apply(const PlannerOptions& base) const {
  PlannerOptions o = base;
  if (naive_) {
    const PlannerOptions naive = PlannerOptions::NaiveAugmentedRrt();
    o.obstacle_weight = naive.obstacle_weight;
    o.obstacle_sampler = naive.obstacle_sampler;
    o.robot_sampler = naive.robot_sampler;
    o.interpolation = naive.interpolation;
    o.extend = naive.extend;
    o.bidirectional = naive.bidirectional;
    o.translate_when_blocked = naive.translate_when_blocked;
    o.goal_connect = naive.goal_connect;
    o.rotation_sampler = naive.rotation_sampler;
    o.push_away = naive.push_away;
    o.narrow_sampler = naive.narrow_sampler;
  }
  if (Given(time_limit_option_)) o.time_limit_s = time_limit_s_;
  if (Given(seed_option_)) o.seed = seed_;
  if (Given(threads_option_)) o.threads = threads_;
  if (Given(resolution_option_)) o.resolution = resolution_;
  if (Given(range_option_)) o.range = range_;
  if (Given(max_iterations_option_)) o.max_iterations = max_iterations_;
  if (Given(max_nodes_option_)) o.max_nodes = max_nodes_;
  if (Given(goal_bias_option_)) o.goal_bias = goal_bias_;
  if (Given(obstacle_weight_option_)) o.obstacle_weight = obstacle_weight_;
  if (Given(obstacle_sampler_option_)) o.obstacle_sampler = *ParseObstacleSampler(obstacle_sampler_);
  if (Given(robot_sampler_option_)) o.robot_sampler = *ParseRobotSampler(robot_sampler_);
  if (Given(interpolation_option_)) o.interpolation = *ParseObstacleInterpolation(interpolation_);
  if (Given(extend_option_)) o.extend = *ParseExtendKind(extend_);
  if (Given(bidirectional_option_)) o.bidirectional = bidirectional_;
  if (Given(translate_option_)) o.translate_when_blocked = translate_;
  if (Given(goal_connect_option_)) o.goal_connect = goal_connect_;
  if (Given(rotation_sampler_option_)) o.rotation_sampler = *ParseRotationSampler(rotation_sampler_);
  if (Given(push_away_option_)) o.push_away = push_away_;
  if (Given(narrow_sampler_option_)) o.narrow_sampler = *ParseNarrowSampler(narrow_sampler_);
  return o;
}

collision::Backend PlannerFlags::Backend() const {
  return collision::ParseBackend(collision_).value_or(collision::Backend::kBullet);
}

}  // namespace nudge::cli

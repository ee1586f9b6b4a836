#include "core/solve/part_necessity.h"

#include <string>

#include "core/util/demand.h"

namespace nudge {

PartNecessity TestNecessity(const Scene& scene, std::size_t slot, const PlannerOptions& options,
                            const CheckerFactory& make_checker, const LevelSettings& settings,
                            std::uint64_t stream, LevelOutcome* level_out) {
  std::vector<double> plays = ActivePlays(scene);
  NUDGE_DEMAND(slot < plays.size(), "TestNecessity: offset index " + std::to_string(slot) + " of " +
                                        std::to_string(plays.size()));
  plays[slot] = 0.0;
  LevelOutcome level = RunPlayLevel(scene, plays, options, make_checker, settings, stream);
  PartNecessity n;
  n.needed = !level.Solved();
  n.trials = static_cast<int>(level.trials.size());
  n.successes = level.successes;
  n.time_s = level.time_s;
  n.iterations = level.iterations;
  n.trial_time_s = settings.trial_time_s > 0.0 ? settings.trial_time_s : 0.0;
  n.trial_iterations = settings.trial_iterations;
  n.interrupted = level.interrupted && !level.Solved();
  n.out_of_time = level.out_of_time && !level.Solved();
  if (level_out != nullptr) *level_out = std::move(level);
  return n;
}

}  // namespace nudge

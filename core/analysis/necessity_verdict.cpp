#include "core/analysis/necessity_verdict.h"
#include "core/util/json_values.h"

namespace nudge {

nlohmann::json ToJson(const PartNecessity& n) {
  return {{"verdict", n.needed ? "needed" : "not_needed"},
          {"trials", n.trials},
          {"successes", n.successes},
          {"time_s", n.time_s},
          {"iterations", n.iterations},
          {"trial_time_s", n.trial_time_s},
          {"trial_iterations", OrNull(n.trial_iterations)},
          {"interrupted", n.interrupted},
          {"out_of_time", n.out_of_time},
          {"tested_play", n.tested_play},
          {"proven", n.proven},
          {"from_earlier_path", n.from_earlier_path}};
}

}  // namespace nudge

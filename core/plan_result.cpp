#include "core/plan_result.h"

namespace nudge {


}  // namespace nudge

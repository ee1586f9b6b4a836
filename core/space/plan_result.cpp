#include "core/space/plan_result.h"

namespace nudge {


}  // namespace nudge

#include "core/util/demand.h"

#include <cstdio>
#include <cstdlib>

namespace nudge::internal {

void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "nudge: internal error: %s\n  at %s:%d: `%s` is false\n", message.c_str(), file,
               line, condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace nudge::internal

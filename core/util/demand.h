#pragma once
// NUDGE_DEMAND(condition, message): the check of an internal invariant, on in every build
// type (as Drake's DRAKE_DEMAND). When `condition` is false it prints to stderr
//
//     nudge: internal error: <message>
//       at <file>:<line>: `<condition>` is false
//
// and aborts. `message` (a std::string or a C string) says which invariant broke; it is
// evaluated only when the condition is false. For a programming error inside nudge, never
// for bad input: a scene, a mesh or a flag the user got wrong throws InputError instead.

#include <string>

namespace nudge::internal {

/// Prints the failure of NUDGE_DEMAND and aborts; called only by the macro.
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);

}  // namespace nudge::internal

#define NUDGE_DEMAND(condition, message)                                              \
  do {                                                                                \
    if (!(condition)) [[unlikely]]                                                    \
      ::nudge::internal::DemandFailed(#condition, __FILE__, __LINE__, (message));     \
  } while (false)

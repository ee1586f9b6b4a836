#pragma once
// Whether an active part must move (issue 5, "Which parts must move"): the part's play is
// set to zero (it becomes passive: it may not move at all) while every other part keeps
// its play, and R trials plan that scene (core/solve/play_level.h). No trial finds a verified
// path: `needed`, with the evidence (trials, their time and iterations: an RRT cannot
// prove that no path exists, so this is evidence, not proof); a path: `not_needed` (proof:
// the path exists with the part fixed). The verdict itself is core/analysis/necessity_verdict.h.

#include <cstddef>
#include <cstdint>

#include "core/analysis/necessity_verdict.h"
#include "core/solve/play_level.h"

namespace nudge {

/// The necessity test of the part with offset index `slot` (see the header comment);
/// `level_out`, when given, receives the level's outcome (its path when not needed).
PartNecessity TestNecessity(const Scene& scene, std::size_t slot, const PlannerOptions& options,
                            const CheckerFactory& make_checker, const LevelSettings& settings,
                            std::uint64_t stream, LevelOutcome* level_out = nullptr);

}  // namespace nudge

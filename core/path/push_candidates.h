#pragma once
// The directions a push of the robot off the active parts it touches tries, shared by the
// post-processing's zeroing (core/path/displacement_zeroing.h) and the min-play local
// optimiser (core/analysis/local_optimiser.h): a part touched would escape along u, so the
// robot moves along -u. In order, duplicates dropped:
//   1. the caller's leading directions (a hint, the round's directions);
//   2. per part touched: its offset at the contact and on configurations i - 1 .. i + 2 of
//      the path (the way the path already moves it there);
//   3. per part touched, with a depth analyser: its escape direction at the contact, the
//      robot shifted by -offset (the same relative placement at the part's original pose,
//      where the analyser measures);
//   4. the six axis directions.
// Zero and non-finite vectors are skipped; the rest are normalised.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"

namespace nudge {

/// The offset index of the active scene part `part` in `space`; aborts when the part is
/// not one of the space's active parts (a contact set and a space of different scenes).
std::size_t SlotOfPart(const ConfigSpace& space, std::size_t part);

/// The candidates of a push at `contact` (on segment i of `path`, or path[i] itself)
/// touching the active parts `contacts.active` (see the header comment). `analyser` may
/// be null.
std::vector<Eigen::Vector3d> PushCandidates(const ConfigSpace& space, const Path& path, std::size_t i,
                                            const Configuration& contact, const ContactSet& contacts,
                                            const std::vector<Eigen::Vector3d>& leading,
                                            PenetrationDepthAnalyser* analyser);

}  // namespace nudge

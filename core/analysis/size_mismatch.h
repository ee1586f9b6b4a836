#pragma once
// A warning when the robot and the parts differ in size by more than kSizeMismatchRatio
// times (issue 22: a robot 1000 times smaller than the parts, a unit slip in one mesh,
// passed without a word and made every default wrong). The robot's size is its bounding
// diameter (twice Body::BoundingRadius), the parts' the median diagonal of their world
// boxes (a typical part: one large housing or a few tiny screws do not set it).

#include <string>

#include "core/scene/scene.h"

namespace nudge {

inline constexpr double kSizeMismatchRatio = 100.0;

/// The warning text ("the robot peg is 1000 times smaller than the parts (...): a unit
/// slip? ..."), or "" when the sizes agree within kSizeMismatchRatio, or there is no part
/// or no size to compare.
std::string SizeMismatchWarning(const Scene& scene);

}  // namespace nudge

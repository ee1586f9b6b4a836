#pragma once
// OMPL's path files for a rigid body: what ompl::geometric::PathGeometric::printAsMatrix
// writes for a state of SE3StateSpace (OMPL.app's rigid-body problems), one state per line,
// its reals in the space's order: the position x y z, then the rotation quaternion
// qx qy qz qw (SO3StateSpace::StateType holds x, y, z, w in that order), each followed by a
// space, then an empty line after the last state. nudge writes 17 significant digits
// (OMPL's stream default is 6) so that a path reads back as it was.
//
// Only the robot's pose is in such a file: a rigid SE3 path has no place for the active
// parts' offsets (path.csv has them).

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/geometry/pose.h"
#include "core/space/plan_result.h"

namespace nudge {

/// One line per configuration: the robot's pose.
void WriteOmplPath(std::ostream& out, const Path& path);
std::string OmplPathText(const Path& path);

/// The poses of an OMPL SE3 path file: blank lines are skipped, every other line must hold
/// seven finite numbers (x y z qx qy qz qw) with a non-zero quaternion (normalised when it
/// is further than 1e-12 from unit norm, as printAsMatrix's 6 digits leave it). Throws
/// InputError naming `file_name` and the line otherwise, or when there is no state.
std::vector<Pose> ReadOmplPath(std::istream& in, const std::string& file_name);

}  // namespace nudge

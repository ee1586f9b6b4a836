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
//   3b. with two parts or more touched, the sum of their ways out (each part's offset at
//      the contact, else the first leading direction, else its escape direction, as unit
//      vectors): a robot between two parts clears both only by a push across both;
//   4. the axis directions (AxisDirections at the contact's robot rotation).
// Zero and non-finite vectors are skipped; the rest are normalised.
//
// The axis directions are the world's six and the robot's own six at its pose (the columns
// of its rotation, +-): an assembly need not be modelled along the world axes, and a robot
// moving in a channel or a slot is mostly aligned with it, so its own axes run along the
// walls where the world's run across them. For a robot at the identity the two sets are one.

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"

namespace nudge {

/// The offset index of the active scene part `part` in `space`; aborts when the part is
/// not one of the space's active parts (a contact set and a space of different scenes).
std::size_t SlotOfPart(const ConfigSpace& space, std::size_t part);

/// +-x, +-y, +-z of the world, then the robot's own +-x, +-y, +-z at `robot_rotation`
/// (those within 1e-9 of one before left out), unit vectors in the world frame: the
/// directions of axis pushes, and the axes of rotation pushes.
std::vector<Eigen::Vector3d> AxisDirections(const Eigen::Quaterniond& robot_rotation);

/// The candidates of a push at `contact` (on segment i of `path`, or path[i] itself)
/// touching the active parts `contacts.active` (see the header comment). `analyser` may
/// be null.
std::vector<Eigen::Vector3d> PushCandidates(const ConfigSpace& space, const Path& path, std::size_t i,
                                            const Configuration& contact, const ContactSet& contacts,
                                            const std::vector<Eigen::Vector3d>& leading,
                                            PenetrationDepthAnalyser* analyser);

}  // namespace nudge

#pragma once
// A search-needed scene with a hand-known answer (issue 20): a block at the dead end of a
// channel with two bends, pins standing in its legs, two needed and two decoys. The
// straight line from start to goal runs through solid walls, so goal-connect's push does
// not solve it: the robot has to go round both corners.
//
// Geometry (mm), the channel in the x-y plane between a floor and a ceiling:
//   robot: the cube [-2, 2]^3; every leg is 5 wide and 5 high, so the robot has 0.5 on
//   each side (the bounds keep its reference point within z in [-0.1, 0.1], and the
//   floor and ceiling at z = -/+2.5 keep it from turning much).
//   leg A: along +x at y = 0, from the dead end (wall at x = -2.5) to the first bend at
//   x = 30; leg B: along +y at x = 30, from y = 0 to the second bend at y = 30; leg C:
//   along +x at y = 30, from x = 30 to the open end at x = 70.
//   start (0, 0, 0) at the dead end, goal (75, 30, 0) beyond the open end.
// Pins (active, play 3, z spanning the channel's height):
//   pin-a in leg A, x in [14, 16], standing on the wall y = -2.5 and intruding 1.5 mm
//     (y up to -1): the robot can keep 0.5 off the centre line (1 of clearance in all), so pin-a needs 0.5
//     along -y;
//   pin-b in leg B, y in [14, 16], standing on the wall x = 32.5 and intruding 1.75 mm:
//     it needs 0.75 along +x;
//   decoy-c in leg C, x in [45, 47], on the wall y = 32.5 and intruding 0.4 mm (< 0.5):
//     the robot passing below y = 30.1 stays off it; not needed;
//   decoy-d in the dead end behind the start, x in [-2.5, -2.2], y in [-2.5, 2.5]: the
//     robot at the start is 0.2 off it and never has to go back; not needed.
// The minimal plays are infima (a path at play p exists for every p above them and none
// below): 0.5, 0.75, 0, 0.

#include <array>
#include <string>

#include <Eigen/Core>

#include "core/scene/scene.h"
#include "tests/core/box_scenes.h"

namespace nudge::testing {

struct ChannelTruth {
  const char* part;
  bool needed;
  double minimal_play;
};

inline constexpr std::array<ChannelTruth, 4> kBendChannelTruth{{
    {"pin-a", true, 0.5},
    {"pin-b", true, 0.75},
    {"decoy-c", false, 0.0},
    {"decoy-d", false, 0.0},
}};

inline Scene BendChannelScene() {
  using V = Eigen::Vector3d;
  const double h = 4.0;  // walls span z in [-h, h]
  Scene s = BoxScene({2, 2, 2},
                     {
                         BoxPart("floor", V(-5, -5, -h), V(80, 35, -2.5)),
                         BoxPart("ceiling", V(-5, -5, 2.5), V(80, 35, h)),
                         BoxPart("wall-below-a", V(-5, -5, -2.5), V(35, -2.5, 2.5)),
                         BoxPart("dead-end", V(-5, -2.5, -2.5), V(-2.5, 2.5, 2.5)),
                         BoxPart("wall-inner", V(-5, 2.5, -2.5), V(27.5, 35, 2.5)),
                         BoxPart("wall-outer", V(32.5, -5, -2.5), V(70, 27.5, 2.5)),
                         BoxPart("wall-above-c", V(27.5, 32.5, -2.5), V(70, 35, 2.5)),
                         BoxPart("pin-a", V(14, -2.5, -2.5), V(16, -1.0, 2.5), 3.0),
                         BoxPart("pin-b", V(30.75, 14, -2.5), V(32.5, 16, 2.5), 3.0),
                         BoxPart("decoy-c", V(45, 32.1, -2.5), V(47, 32.5, 2.5), 3.0),
                         BoxPart("decoy-d", V(-2.5, -2.5, -2.5), V(-2.2, 2.5, 2.5), 3.0),
                     },
                     V(-0.5, -0.5, -0.1), V(77, 30.5, 0.1));
  s.name = "bend-channel";
  s.robot.start.position = V(0, 0, 0);
  s.robot.goal.position = V(75, 30, 0);
  return s;
}

}  // namespace nudge::testing

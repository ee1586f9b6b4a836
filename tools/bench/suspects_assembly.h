#pragma once
// A generated assembly for `nudge-bench suspects`: the removal of a cube out of a cup past
// two sliding lids, among many far-away parts, every part but the cup a suspect.
//
// The robot is the cube [-1, 1]^3 at the origin, in a cup (passive: floor and four walls,
// outside [-2.5, 2.5]^2 x [-2.5, 1.5], the hole [-1.5, 1.5]^2 open above z = -1.5). Two
// lids on the walls, z in [1.5, 2], x in [0.25, 2.5] and [-2.5, -0.25] (y in [-2.5, 2.5]),
// leave a slot 0.5 wide over the hole: the cube (2 wide) comes out only with the lids moved
// apart by 1.5 in all, so with a play of 1 each both are needed (truth: the slot's width).
// The far parts are cubes [-0.5, 0.5]^3 on a square grid of spacing 4 in the plane z = 0
// outside the square |x|, |y| < 12 (nearest the cup, 9.5 from its wall). The goal is
// `remove: {direction: [0, 0, 1]}`, the bounds those of the scene format's default. Every
// part but the cup gets the play (as `--suspects all:PLAY` with `except: [cup]`).

#include "core/scene/scene.h"

namespace nudge::bench {

/// The assembly with `far_parts` far cubes and every suspect's play `play`.
Scene SuspectsAssembly(int far_parts, double play);

}  // namespace nudge::bench

#pragma once
// The whole world of a scene moved by one rigid motion X: every part's pose, the robot's
// start and goal, a removal goal's direction, and the bounds. What a designer's assembly
// looks like in another frame (a STEP file placed at an angle, a sub-assembly inserted
// turned); nothing in it changes which parts must move or by how much, so it is how
// `nudge-bench decoys --turn` and the tests check that nudge is not tied to the world axes.
//
// Bounds given in the file become the box of the moved box, which is larger unless X turns
// by quarter turns only: a scene closed round its robot keeps its answers, one that relies on
// the bounds to keep the robot from going round a part (rotate-slot's wall) may not. Default
// bounds are the format's default of the moved scene (DefaultBounds).

#include "core/geometry/pose.h"
#include "core/scene/scene.h"

namespace nudge {

/// `scene` with every pose P replaced by X P and the bounds as above; the name gains
/// " moved" unless X is the identity.
Scene MovedScene(Scene scene, const Pose& X);

}  // namespace nudge

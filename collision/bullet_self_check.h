#pragma once
// A run-time check that the Bullet library nudge runs on is the double-precision build its
// headers were compiled for. Debian ships float and double builds side by side; double
// headers linked against the float libraries link silently and then answer wrongly
// (overlapping boxes reported as not penetrating). nudge refuses to run in that state.

#include <string>

namespace nudge::collision {

/// Empty when Bullet answers a known query correctly: two unit boxes overlapping by 0.25
/// along x, whose penetration depth is 0.25, and two boxes 0.5 apart, whose distance is
/// 0.5. Otherwise a message saying what was wrong.
std::string BulletBuildProblem();

/// sizeof(btScalar) as compiled into nudge: 8 for the double build.
int BulletScalarBytes();

}  // namespace nudge::collision

// Built on purpose against the wrong Bullet: double-precision headers, float libraries
// (what find_package(Bullet) or bullet.pc would give). The self-check must notice; the test
// passes only when it does, so a check that cannot fail would be caught here.
#include <iostream>
#include "collision/bullet_self_check.h"
int main() {
  const std::string p = nudge::collision::BulletBuildProblem();
  std::cout << "scalar bytes " << nudge::collision::BulletScalarBytes() << "\n";
  std::cout << (p.empty() ? "no problem found" : "mismatch detected: " + p) << "\n";
  return p.empty() ? 1 : 0;
}

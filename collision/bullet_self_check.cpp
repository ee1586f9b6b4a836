#include "collision/bullet_self_check.h"

#include <cmath>
#include <sstream>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <LinearMath/btTransform.h>

namespace nudge::collision {
namespace {

struct Answer {
  bool ok = false;
  double distance = 0.0;  // signed: negative when penetrating
};

Answer SignedDistance(double dx) {
  btBoxShape a(btVector3(0.5, 0.5, 0.5));
  btBoxShape b(btVector3(0.5, 0.5, 0.5));
  a.setMargin(0.0);
  b.setMargin(0.0);
  btTransform ta = btTransform::getIdentity();
  btTransform tb = btTransform::getIdentity();
  // A small rotation keeps EPA away from its coplanar-face weakness.
  tb.setRotation(btQuaternion(btVector3(0, 0, 1), 1e-7));
  tb.setOrigin(btVector3(dx, 0, 0));
  btGjkEpaSolver2::sResults r;
  Answer out;
  const btVector3 guess(1, 0, 0);
  if (btGjkEpaSolver2::Distance(&a, ta, &b, tb, guess, r)) {
    out.ok = true;
    out.distance = r.distance;
  } else if (btGjkEpaSolver2::Penetration(&a, ta, &b, tb, guess, r)) {
    out.ok = true;
    out.distance = r.distance;  // negative depth
  }
  return out;
}

}  // namespace

int BulletScalarBytes() { return static_cast<int>(sizeof(btScalar)); }

std::string BulletBuildProblem() {
  std::ostringstream problem;
  if (sizeof(btScalar) != sizeof(double))
    problem << "nudge was compiled against single-precision Bullet headers; ";
  const Answer apart = SignedDistance(1.5);   // gap 0.5
  const Answer inside = SignedDistance(0.75);  // depth 0.25
  if (!apart.ok || std::abs(apart.distance - 0.5) > 1e-6)
    problem << "separated boxes: distance " << apart.distance << " (ok=" << apart.ok
            << "), expected 0.5; ";
  if (!inside.ok || std::abs(inside.distance + 0.25) > 1e-3)
    problem << "overlapping boxes: signed distance " << inside.distance << " (ok=" << inside.ok
            << "), expected -0.25; ";
  std::string text = problem.str();
  if (!text.empty())
    text += "the Bullet libraries linked do not match the double-precision headers "
            "(link bullet-float64, not bullet)";
  return text;
}

}  // namespace nudge::collision

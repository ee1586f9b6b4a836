#pragma once
// Factories for the collision backends behind core/space/collision_checker.h. Bullet is the
// default backend; FCL (BVHModel<OBBRSS>) is the second one and the tests' oracle.

#include <memory>
#include <optional>
#include <string>

#include "core/space/collision_checker.h"
#include "core/scene/scene.h"

namespace nudge::collision {

enum class Backend { kBullet, kFcl };

std::string ToString(Backend backend);              ///< "bullet" | "fcl"
std::optional<Backend> ParseBackend(const std::string& text);
std::string ChoicesBackend();                       ///< "bullet | fcl"

/// Builds the backend's geometry for the scene (trees over every mesh); the checker and its
/// clones share it. Aborts if the Bullet library linked is not the double build
/// (collision/bullet_self_check.h).
std::unique_ptr<CollisionChecker> MakeChecker(const Scene& scene, Backend backend,
                                              const CheckerOptions& options = {});
std::unique_ptr<CollisionChecker> MakeBulletChecker(const Scene& scene,
                                                    const CheckerOptions& options = {});
/// FCL reports surface contact as it computes it (contact_tolerance is not applied to
/// surfaces); solid semantics for closed meshes are added with the same point-in-solid
/// test as the Bullet backend.
std::unique_ptr<CollisionChecker> MakeFclChecker(const Scene& scene,
                                                 const CheckerOptions& options = {});

}  // namespace nudge::collision

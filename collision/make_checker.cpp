#include "collision/make_checker.h"

namespace nudge::collision {

std::string ToString(Backend backend) { return backend == Backend::kBullet ? "bullet" : "fcl"; }

std::optional<Backend> ParseBackend(const std::string& text) {
  if (text == "bullet") return Backend::kBullet;
  if (text == "fcl") return Backend::kFcl;
  return std::nullopt;
}

std::string ChoicesBackend() { return "bullet | fcl"; }

std::unique_ptr<CollisionChecker> MakeChecker(const Scene& scene, Backend backend,
                                              const CheckerOptions& options) {
  return backend == Backend::kBullet ? MakeBulletChecker(scene, options)
                                     : MakeFclChecker(scene, options);
}

}  // namespace nudge::collision

#include "core/scene/scene_motion.h"

#include <Eigen/Geometry>

namespace nudge {

Scene MovedScene(Scene scene, const Pose& X) {
  const bool identity = X.position.isZero(0.0) && X.rotation.isApprox(Eigen::Quaterniond::Identity(), 0.0);
  for (Part& part : scene.parts) part.pose = X * part.pose;
  scene.robot.start = X * scene.robot.start;
  scene.robot.goal = X * scene.robot.goal;
  if (scene.removal && scene.removal->direction)
    scene.removal->direction = (X.rotation * *scene.removal->direction).normalized();
  if (scene.bounds.from_file) {
    Eigen::AlignedBox3d box;
    for (int corner = 0; corner < 8; ++corner)
      box.extend(X * Eigen::Vector3d(corner & 1 ? scene.bounds.max.x() : scene.bounds.min.x(),
                                     corner & 2 ? scene.bounds.max.y() : scene.bounds.min.y(),
                                     corner & 4 ? scene.bounds.max.z() : scene.bounds.min.z()));
    scene.bounds.min = box.min();
    scene.bounds.max = box.max();
  } else {
    scene.bounds = DefaultBounds(scene);
  }
  if (!identity) scene.name += " moved";
  return scene;
}

}  // namespace nudge

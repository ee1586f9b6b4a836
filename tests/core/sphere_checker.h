#pragma once
// A CollisionChecker on spheres, with exact analytic answers: the robot is the ball of its
// bounding radius about its reference point, each part the ball of its mesh's radius about
// its (displaced) origin. Tests the interface's own logic (input checks, motion stepping,
// clearance skipping, play clearance) independently of any collision library.

#include <memory>
#include <string>

#include "core/space/collision_checker.h"

namespace nudge::testing {

/// A regular tetrahedron whose vertices lie at distance `radius` from the origin.
inline TriangleMesh TetraOfRadius(double radius) {
  TriangleMesh m;
  const double s = radius / std::sqrt(3.0);
  m.vertices = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

inline CheckerOptions WithSkipping(CheckerOptions options, bool skip) {
  options.skip_free_poses = skip;
  return options;
}

class SphereChecker final : public CollisionChecker {
 public:
  /// clearance: answer DoClearance with the exact distance, and let CheckMotion use it.
  SphereChecker(const Scene& scene, CheckerOptions options, bool clearance)
      : CollisionChecker(scene, WithSkipping(options, clearance)), scene_(scene), clearance_(clearance) {}
  std::string BackendName() const override { return "spheres"; }
  int clearance_calls = 0;
  int plain_calls = 0;

 private:
  double Distance(const Configuration& c, std::size_t i) const {
    Eigen::Vector3d centre = scene_.parts[i].pose.position;
    const auto& active = ActiveParts();
    for (std::size_t k = 0; k < active.size(); ++k)
      if (active[k] == i) centre += c.offsets[k];
    return (centre - c.robot.position).norm() - RobotRadius() - scene_.parts[i].mesh.RadiusAbout();
  }
  bool Touches(const Configuration& c, std::size_t i) const { return Distance(c, i) <= ContactTolerance(); }
  ContactSet DoContacts(const Configuration& c) override {
    ContactSet out;
    for (std::size_t i = 0; i < scene_.parts.size(); ++i)
      if (Touches(c, i)) (scene_.parts[i].Active() ? out.active : out.passive).push_back(i);
    return out;
  }
  bool DoInCollision(const Configuration& c) override {
    ++plain_calls;
    for (std::size_t i = 0; i < scene_.parts.size(); ++i)
      if (Touches(c, i)) return true;
    return false;
  }
  bool DoTouchesPart(const Configuration& c, std::size_t i) override { return Touches(c, i); }
  std::unique_ptr<CollisionChecker> DoClone() const override {
    return std::make_unique<SphereChecker>(*this);
  }
  Clearance DoClearance(const Configuration& c, double cap, double useful) override {
    (void)useful;
    if (!clearance_) return Clearance{DoInCollision(c), 0.0};
    ++clearance_calls;
    double d = cap;
    for (std::size_t i = 0; i < scene_.parts.size(); ++i) d = std::min(d, Distance(c, i));
    if (d <= ContactTolerance()) return Clearance{true, 0.0};
    return Clearance{false, d};
  }

  Scene scene_;
  bool clearance_;
};

inline Scene SphereScene(double robot_radius, std::vector<std::pair<Eigen::Vector3d, double>> balls,
                         std::vector<double> plays = {}) {
  Scene s;
  s.robot.mesh = TetraOfRadius(robot_radius);
  for (std::size_t i = 0; i < balls.size(); ++i) {
    Part p;
    p.name = "ball" + std::to_string(i);
    p.mesh = TetraOfRadius(balls[i].second);
    p.pose.position = balls[i].first;
    p.play = i < plays.size() ? plays[i] : 0.0;
    s.parts.push_back(p);
  }
  return s;
}

}  // namespace nudge::testing

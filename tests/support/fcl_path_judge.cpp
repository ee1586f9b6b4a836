#include "tests/support/fcl_path_judge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace nudge::judge {
namespace {

using Model = fcl::BVHModel<fcl::OBBRSSd>;
using Vec = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Triangle = std::array<std::uint32_t, 3>;

/// An axis-aligned box; empty while min > max.
struct Box {
  Vec min = Vec::Constant(INFINITY);
  Vec max = Vec::Constant(-INFINITY);
  void Add(const Vec& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool FarFrom(const Box& o, double margin) const {
    return ((min.array() - margin) > o.max.array()).any() || ((o.min.array() - margin) > max.array()).any();
  }
  bool Within(const Box& o) const {
    return (min.array() >= o.min.array()).all() && (max.array() <= o.max.array()).all();
  }
  Box Shifted(const Vec& d) const { return {min + d, max + d}; }
};

/// A body as the judge sees it: its triangles in its local frame after welding vertices by
/// exact position and keeping each distinct triangle once (either winding), its FCL model
/// and whether it is closed.
struct Body {
  std::string name;
  std::vector<Vec> vertices;        ///< welded, only those a triangle uses
  std::vector<Triangle> triangles;  ///< distinct, non-degenerate after welding
  /// `triangles` plus the loader's reversed copies (the face two touching solids share is
  /// written once by each): what closedness and the ray parity count, so that a part made
  /// of touching closed boxes is closed and a point inside either box is inside.
  std::vector<Triangle> parity_triangles;
  std::shared_ptr<Model> model;
  bool closed = false;
  Box local_box;
};

Body MakeBody(const std::string& name, const TriangleMesh& mesh) {
  Body body;
  body.name = name;
  std::map<std::array<double, 3>, std::uint32_t> welded;
  auto id = [&](std::uint32_t v) {
    const Vec& p = mesh.vertices.at(v);
    const auto next = static_cast<std::uint32_t>(body.vertices.size());
    const auto [it, added] = welded.try_emplace({p.x(), p.y(), p.z()}, next);
    if (added) body.vertices.push_back(p);
    return it->second;
  };
  std::set<Triangle> seen;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_uses;
  for (const auto& t : mesh.triangles) {
    const Triangle w = {id(t[0]), id(t[1]), id(t[2])};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;  // a segment or a point
    Triangle key = w;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    body.triangles.push_back(w);
  }
  body.parity_triangles = body.triangles;
  for (const auto& t : mesh.reversed_copies) {
    const Triangle w = {id(t[0]), id(t[1]), id(t[2])};
    if (w[0] != w[1] && w[1] != w[2] && w[0] != w[2]) body.parity_triangles.push_back(w);
  }
  for (const Triangle& w : body.parity_triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = w[e], b = w[(e + 1) % 3];
      ++edge_uses[{std::min(a, b), std::max(a, b)}];
    }
  body.closed = !body.triangles.empty() &&
                std::all_of(edge_uses.begin(), edge_uses.end(), [](const auto& e) { return e.second % 2 == 0; });
  for (const Vec& p : body.vertices) body.local_box.Add(p);

  body.model = std::make_shared<Model>();
  std::vector<fcl::Vector3d> points(body.vertices.begin(), body.vertices.end());
  std::vector<fcl::Triangle> faces;
  for (const Triangle& t : body.triangles) faces.emplace_back(t[0], t[1], t[2]);
  body.model->beginModel(static_cast<int>(faces.size()), static_cast<int>(points.size()));
  body.model->addSubModel(points, faces);
  body.model->endModel();
  return body;
}

/// Whether local point p lies inside closed `body`: the parity of the crossings of a ray
/// from p with its triangles (Moller-Trumbore). A ray that grazes an edge, a vertex or lies
/// in a triangle's plane is replaced by the next direction; a point no direction decides
/// (it lies on the surface) counts as inside, which fails the path rather than passes it.
bool Inside(const Body& body, const Vec& p) {
  static const std::array<Vec, 6> kDirections = {
      Vec(1.0, 0.3183, 0.1415).normalized(),   Vec(-0.2718, 1.0, 0.5772).normalized(),
      Vec(0.1618, -0.4142, 1.0).normalized(),  Vec(-1.0, -0.7071, 0.2361).normalized(),
      Vec(0.6931, 0.1234, -1.0).normalized(),  Vec(-0.3333, -1.0, -0.8660).normalized()};
  constexpr double kEps = 1e-9;
  for (const Vec& d : kDirections) {
    int crossings = 0;
    bool grazed = false;
    for (const Triangle& t : body.parity_triangles) {
      const Vec& a = body.vertices[t[0]];
      const Vec e1 = body.vertices[t[1]] - a, e2 = body.vertices[t[2]] - a;
      const Vec pvec = d.cross(e2);
      const double det = e1.dot(pvec);
      const Vec s = p - a;
      const double scale = e1.norm() * e2.norm();
      if (std::abs(det) <= kEps * scale) {  // the ray is parallel to the triangle's plane
        const Vec n = e1.cross(e2);
        if (std::abs(n.dot(s)) <= kEps * n.norm() * std::max(1.0, s.norm())) grazed = true;
        if (grazed) break;
        continue;
      }
      const double u = s.dot(pvec) / det;
      const Vec qvec = s.cross(e1);
      const double v = d.dot(qvec) / det;
      const double w = 1.0 - u - v;
      if (u < -kEps || v < -kEps || w < -kEps) continue;  // the line misses the triangle
      const double along = e2.dot(qvec) / det;            // where the line meets it, from p
      const double length = std::max({1.0, s.norm(), std::sqrt(scale)});
      if (along < -kEps * length) continue;               // behind p
      if (along <= kEps * length || u <= kEps || v <= kEps || w <= kEps) {
        grazed = true;  // p on the triangle, or the ray through an edge or a vertex
        break;
      }
      ++crossings;
    }
    if (!grazed) return crossings % 2 == 1;
  }
  return true;
}

fcl::Transform3d Transform(const Quat& rotation, const Vec& position) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = rotation.toRotationMatrix();
  X.translation() = position;
  return X;
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::string Point(const Vec& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g, %.9g)", p.x(), p.y(), p.z());
  return buffer;
}

/// The robot's rotation from q0 to q1 along the shorter arc at constant angular speed.
struct Slerp {
  Slerp(const Quat& from, const Quat& to) : q0(from.coeffs()), q1(to.coeffs()) {
    double cosine = q0.dot(q1);
    if (cosine < 0.0) {  // q and -q are one rotation: take the shorter way
      q1 = -q1;
      cosine = -cosine;
    }
    half_angle = std::acos(std::min(1.0, cosine));
  }
  Quat At(double t) const {
    Eigen::Vector4d c;
    if (half_angle < 1e-9) {
      c = q0 + t * (q1 - q0);
    } else {
      const double s = std::sin(half_angle);
      c = (std::sin((1.0 - t) * half_angle) / s) * q0 + (std::sin(t * half_angle) / s) * q1;
    }
    Quat q;
    q.coeffs() = c.normalized();
    return q;
  }
  double Angle() const { return 2.0 * half_angle; }  ///< the rotation's angle, radians

  Eigen::Vector4d q0, q1;
  double half_angle = 0.0;
};

}  // namespace

struct FclPathJudge::Geometry {
  Body robot;
  std::vector<Body> parts;
  std::vector<Box> part_boxes;         ///< world box of each part at its pose
  std::vector<Quat> part_rotations;
  std::vector<Vec> part_positions;
  std::vector<int> offset_of_part;     ///< index into a configuration's offsets, or -1
  std::vector<std::size_t> active;     ///< parts of play > 0, file order
  double robot_radius = 0.0;
  double tolerance = 0.0;

  /// The first part (file order) the robot touches at this pose, with how; nullopt: free.
  std::optional<std::pair<std::size_t, std::string>> FirstContact(
      const Vec& position, const Quat& rotation, const std::vector<Vec>& offsets) const {
    Box robot_box;
    for (const Vec& v : robot.vertices) robot_box.Add(rotation * v + position);
    const fcl::Transform3d X_WR = Transform(rotation, position);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Vec shift = offset_of_part[i] >= 0 ? offsets[static_cast<std::size_t>(offset_of_part[i])] : Vec::Zero();
      const Box part_box = part_boxes[i].Shifted(shift);
      if (robot_box.FarFrom(part_box, tolerance)) continue;
      const Vec part_position = part_positions[i] + shift;
      const fcl::Transform3d X_WP = Transform(part_rotations[i], part_position);
      fcl::CollisionRequestd request(1, false);
      fcl::CollisionResultd result;
      fcl::collide(robot.model.get(), X_WR, parts[i].model.get(), X_WP, request, result);
      if (result.isCollision()) return std::make_pair(i, std::string("the surfaces intersect (FCL collide)"));
      if (tolerance > 0.0) {
        // Only whether the distance is below the tolerance matters: starting the search
        // from it lets FCL prune every pair of boxes at least that far apart, which makes
        // the query about as cheap as collide instead of several times dearer.
        fcl::DistanceRequestd distance_request;
        fcl::DistanceResultd distance(tolerance);
        fcl::distance(robot.model.get(), X_WR, parts[i].model.get(), X_WP, distance_request, distance);
        if (distance.min_distance < tolerance)
          return std::make_pair(i, "the surfaces touch (FCL distance " + Number(distance.min_distance) +
                                       " < contact tolerance " + Number(tolerance) + ")");
      }
      // No surface contact: each body is wholly inside the other or outside it, so one
      // vertex decides, in the other body's frame.
      const Vec robot_vertex_W = rotation * robot.vertices.front() + position;
      if (parts[i].closed && robot_box.Within(part_box) &&
          Inside(parts[i], part_rotations[i].conjugate() * (robot_vertex_W - part_position)))
        return std::make_pair(i, std::string("the robot lies inside the closed part (ray parity)"));
      const Vec part_vertex_W = part_rotations[i] * parts[i].vertices.front() + part_position;
      if (robot.closed && part_box.Within(robot_box) &&
          Inside(robot, rotation.conjugate() * (part_vertex_W - position)))
        return std::make_pair(i, std::string("the part lies inside the closed robot (ray parity)"));
    }
    return std::nullopt;
  }
};

FclPathJudge::FclPathJudge(const Scene& scene, std::optional<double> contact_tolerance)
    : geometry_(std::make_unique<Geometry>()) {
  Geometry& g = *geometry_;
  g.robot = MakeBody(scene.robot.name, scene.robot.mesh);
  for (const Vec& v : g.robot.vertices) g.robot_radius = std::max(g.robot_radius, v.norm());
  Box scene_box;
  for (const Pose* X : {&scene.robot.start, &scene.robot.goal})
    for (const Vec& v : g.robot.vertices) scene_box.Add(X->rotation.normalized() * v + X->position);
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& part = scene.parts[i];
    g.parts.push_back(MakeBody(part.name, part.mesh));
    g.part_rotations.push_back(part.pose.rotation.normalized());
    g.part_positions.push_back(part.pose.position);
    Box box;
    for (const Vec& v : g.parts.back().vertices) box.Add(g.part_rotations.back() * v + part.pose.position);
    g.part_boxes.push_back(box);
    scene_box.Add(box.min);
    scene_box.Add(box.max);
    g.offset_of_part.push_back(part.play > 0.0 ? static_cast<int>(g.active.size()) : -1);
    if (part.play > 0.0) g.active.push_back(i);
  }
  const bool empty = (scene_box.min.array() > scene_box.max.array()).any();
  g.tolerance = contact_tolerance ? *contact_tolerance : 1e-9 * (empty ? 0.0 : (scene_box.max - scene_box.min).norm());
}

FclPathJudge::~FclPathJudge() = default;

double FclPathJudge::ContactTolerance() const { return geometry_->tolerance; }

std::vector<std::string> FclPathJudge::ActivePartNames() const {
  std::vector<std::string> names;
  for (std::size_t i : geometry_->active) names.push_back(geometry_->parts[i].name);
  return names;
}

PathVerdict FclPathJudge::Judge(const Path& path, ObstacleInterpolation mode, double planner_resolution) const {
  const Geometry& g = *geometry_;
  PathVerdict verdict;
  auto fail = [&](std::string why) {
    verdict.free = false;
    verdict.failure = std::move(why);
    return verdict;
  };
  if (path.empty()) return fail("the path is empty");
  if (!(planner_resolution > 0.0) || !std::isfinite(planner_resolution))
    return fail("the planner's resolution must be finite and > 0, got " + Number(planner_resolution));
  for (std::size_t j = 0; j < path.size(); ++j) {
    const Configuration& c = path[j];
    const std::string where = "configuration " + std::to_string(j) + ": ";
    if (c.offsets.size() != g.active.size())
      return fail(where + std::to_string(c.offsets.size()) + " offsets for " + std::to_string(g.active.size()) +
                  " parts of play > 0");
    if (!c.robot.position.allFinite() || !c.robot.rotation.coeffs().allFinite())
      return fail(where + "a non-finite robot pose");
    if (std::abs(c.robot.rotation.squaredNorm() - 1.0) > 1e-6)
      return fail(where + "a rotation that is not a unit quaternion");
    for (const Vec& o : c.offsets)
      if (!o.allFinite()) return fail(where + "a non-finite offset");
  }
  const double step = planner_resolution / kFiner;
  const std::size_t segments = path.size() - 1;

  // One pose: the robot at (position, rotation), the parts displaced by offsets; where()
  // names the pose, only when it is bad (millions of poses may be good).
  auto bad = [&](const Vec& position, const Quat& rotation, const std::vector<Vec>& offsets, std::size_t segment,
                 double t, bool jump, const auto& where) {
    ++verdict.poses;
    const auto contact = g.FirstContact(position, rotation, offsets);
    if (!contact) return false;
    verdict.segment = segment;
    verdict.t = t;
    verdict.jump_pose = jump;
    verdict.part = g.parts[contact->first].name;
    fail(where() + ", robot at " + Point(position) + ": the robot touches '" + verdict.part + "': " + contact->second);
    return true;
  };

  if (bad(path[0].robot.position, path[0].robot.rotation.normalized(), path[0].offsets, 0, 0.0, false,
          [] { return std::string("configuration 0 (the path's first)"); }))
    return verdict;
  for (std::size_t i = 0; i < segments; ++i) {
    const Configuration& a = path[i];
    const Configuration& b = path[i + 1];
    const std::string name = "segment " + std::to_string(i) + " of " + std::to_string(segments);
    const Slerp slerp(a.robot.rotation.normalized(), b.robot.rotation.normalized());
    const Vec travel = b.robot.position - a.robot.position;
    // How far any robot point moves relative to any part: its own sweep, plus the part's
    // when the offsets move with the robot.
    double largest_offset_change = 0.0;
    if (mode == ObstacleInterpolation::kLinear)
      for (std::size_t k = 0; k < a.offsets.size(); ++k)
        largest_offset_change = std::max(largest_offset_change, (b.offsets[k] - a.offsets[k]).norm());
    const double sweep = travel.norm() + g.robot_radius * slerp.Angle() + largest_offset_change;
    const double wanted = std::max(1.0, std::ceil(sweep / step));
    // The jump pose is one pose more; the count stays within kMaxPoses, so that the room
    // left for the next segment cannot wrap around.
    const bool jump = mode == ObstacleInterpolation::kTeleport && a.offsets != b.offsets;
    const double room = static_cast<double>(kMaxPoses - verdict.poses) - (jump ? 1.0 : 0.0);
    if (!std::isfinite(wanted) || wanted > room)
      return fail(name + " needs " + Number(wanted) + " poses at " + Number(step) + " (the planner's resolution " +
                  Number(planner_resolution) + " / " + Number(kFiner) + "): over the judge's cap of " +
                  std::to_string(kMaxPoses) + " poses per path, so the path cannot be judged");
    const auto n = static_cast<std::uint64_t>(wanted);

    if (jump &&
        bad(a.robot.position, a.robot.rotation.normalized(), b.offsets, i, 0.0, true,
            [&] { return name + ", its jump pose (the robot at the segment's start, the offsets already its end's)"; }))
      return verdict;
    std::vector<Vec> offsets = b.offsets;
    for (std::uint64_t k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      const bool end = k == n;
      const Vec position = end ? b.robot.position : Vec(a.robot.position + t * travel);
      const Quat rotation = end ? b.robot.rotation.normalized() : slerp.At(t);
      if (mode == ObstacleInterpolation::kLinear)
        for (std::size_t m = 0; m < offsets.size(); ++m)
          offsets[m] = end ? b.offsets[m] : Vec(a.offsets[m] + t * (b.offsets[m] - a.offsets[m]));
      if (bad(position, rotation, offsets, i, t, false,
              [&] {
                return name + ", t = " + Number(t) + " (pose " + std::to_string(k) + " of " + std::to_string(n) + ")";
              }))
        return verdict;
    }
  }
  return verdict;
}

}  // namespace nudge::judge

#include "render/scene_views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/interpolation.h"

namespace nudge::render {
namespace {

std::vector<Eigen::Vector3d> Corners(const Aabb& box) {
  std::vector<Eigen::Vector3d> out;
  if (box.Empty()) return out;
  for (int i = 0; i < 8; ++i)
    out.emplace_back(i & 1 ? box.max.x() : box.min.x(), i & 2 ? box.max.y() : box.min.y(),
                     i & 4 ? box.max.z() : box.min.z());
  return out;
}

void Append(std::vector<Eigen::Vector3d>& to, const std::vector<Eigen::Vector3d>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

std::string Number(double v) {
  char buffer[32];
  if (std::abs(v) >= 1000.0)
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
  else
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::string UnitsText(Units units) { return UnitsName(units); }

// A point of the body near the centre of its world box: where its label points.
Eigen::Vector3d LabelAnchor(const TriangleMesh& mesh, const Pose& pose) {
  const Aabb box = WorldBounds(mesh, pose);
  const Eigen::Vector3d c_local = pose.Inverse() * box.Centre();
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d anchor = box.Centre();
  for (const auto& t : mesh.triangles) {
    // Triangle centroids: on the surface, and spread over large faces too.
    const Eigen::Vector3d p = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    const double d = (p - c_local).squaredNorm();
    if (d < best) {
      best = d;
      anchor = pose * p;
    }
  }
  return anchor;
}

// The meshes of a scene in a RenderScene: robot first, then the parts in order.
struct Meshes {
  std::size_t robot = 0;
  std::vector<std::size_t> parts;
};

Meshes AddMeshes(const Scene& scene, RenderScene& rs) {
  Meshes m;
  m.robot = rs.AddMesh(scene.robot.mesh);
  for (const Part& p : scene.parts) m.parts.push_back(rs.AddMesh(p.mesh));
  return m;
}

void AddObject(RenderScene& rs, std::size_t mesh, const Pose& pose, const Colour& colour, Shading shading,
               bool on_top = false) {
  rs.objects.push_back({mesh, pose, colour, shading, on_top});
}

// Passive parts in a close-up are context only: fainter than in the overview.
constexpr Colour kPassiveContext = Palette::kPassive.WithAlpha(0.25);

Pose Displaced(const Part& part, const Eigen::Vector3d& offset) {
  Pose p = part.pose;
  p.position += offset;
  return p;
}

// Where the active part with this scene index sits in the offsets, or -1.
int ActiveOrdinal(const Scene& scene, std::size_t part_index) {
  const auto active = scene.ActivePartIndices();
  for (std::size_t q = 0; q < active.size(); ++q)
    if (active[q] == part_index) return static_cast<int>(q);
  return -1;
}

std::vector<LegendEntry> Legend(const Scene& scene, bool ghosts, bool arrows, bool trace, bool robot_ghosts) {
  std::vector<LegendEntry> legend;
  legend.push_back({Palette::kRobot, "robot (" + scene.robot.name + ")"});
  if (robot_ghosts) legend.push_back({Palette::kRobotGhost, "robot along the path"});
  if (trace) legend.push_back({Palette::kTrace, "path of the robot's reference point", true});
  legend.push_back({Palette::kActive, ghosts ? "active part, displaced" : "active part"});
  if (ghosts) legend.push_back({Palette::kActiveGhost, "active part, original pose"});
  legend.push_back({Palette::kPassive, "passive part"});
  if (arrows) legend.push_back({Palette::kArrow, "displacement", true});
  return legend;
}

// Frames the points; with an orthographic camera the eye then moves back along the view
// (which changes nothing in the image) until `everything` lies between near and far, so
// that context outside the framed points is not cut by the clipping planes.
Camera Frame(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& view, const ViewOptions& o,
             const Aabb& everything = {}) {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(view.normalized().dot(up)) > 0.99) up = Eigen::Vector3d::UnitY();
  Camera c = FrameCamera(points, view, up, static_cast<double>(o.width) / o.height, o.framing);
  if (c.projection == Projection::kOrthographic && !everything.Empty()) {
    const Eigen::Vector3d f = c.Forward();
    double lo = 1e300, hi = -1e300;
    for (const Eigen::Vector3d& p : Corners(everything)) {
      lo = std::min(lo, (p - c.eye).dot(f));
      hi = std::max(hi, (p - c.eye).dot(f));
    }
    if (lo < 2.0 * c.near) {
      const double shift = 2.0 * c.near - lo;
      c.eye -= shift * f;
      hi += shift;
    }
    c.far = std::max(c.far, hi + c.near);
  }
  return c;
}

double Diagonal(const std::vector<Eigen::Vector3d>& points) {
  Aabb box;
  for (const auto& p : points) box.Extend(p);
  return std::max(box.Size().norm(), 1e-9);
}

// An arrow from `from` along d, at least min_length long.
Arrow DisplacementArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& d, double min_length, double radius) {
  Arrow a;
  a.from = from;
  const double n = d.norm();
  a.to = n > 0.0 ? Eigen::Vector3d(from + d * (std::max(n, min_length) / n)) : from;
  a.colour = Palette::kArrow;
  a.radius = radius;
  a.on_top = true;
  return a;
}

// Robot poses evenly spaced along the path by the distance its reference point travels.
std::vector<Pose> PosesAlong(const Path& path, int count) {
  std::vector<Pose> out;
  if (path.empty()) return out;
  if (path.size() == 1 || count < 2) return {path.front().robot};
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    s[i] = s[i - 1] + (path[i].robot.position - path[i - 1].robot.position).norm();
  const bool by_index = s.back() <= 0.0;
  for (int k = 0; k < count; ++k) {
    const double f = static_cast<double>(k) / (count - 1);
    const double target = by_index ? f * (path.size() - 1) : f * s.back();
    std::size_t i = 0;
    if (by_index) {
      i = std::min<std::size_t>(static_cast<std::size_t>(target), path.size() - 2);
    } else {
      while (i + 2 < path.size() && s[i + 1] < target) ++i;
    }
    const double len = by_index ? 1.0 : s[i + 1] - s[i];
    const double t = by_index ? target - i : (len > 0.0 ? (target - s[i]) / len : 0.0);
    out.push_back(Interpolate(path[i], path[i + 1], std::clamp(t, 0.0, 1.0), ObstacleInterpolation::kLinear).robot);
  }
  return out;
}

// Probe rendering for the close-up's view direction: the share of a part's pixels that
// stay visible with the opaque things of the picture in place.
int CountPixels(const Image& image, int channel) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int v = image.rgba[i + channel];
    const int o1 = image.rgba[i + (channel + 1) % 3], o2 = image.rgba[i + (channel + 2) % 3];
    if (v > 40 && v > 2 * std::max(o1, o2)) ++n;
  }
  return n;
}

}  // namespace

std::string DisplacementText(const Eigen::Vector3d& displacement, Units units) {
  if (displacement.norm() <= 0.0) return "not displaced";
  return Number(displacement.norm()) + " " + UnitsText(units) + " towards " + DescribeDirection(displacement);
}

PictureView OverviewView(const Scene& scene, const Path& path, const std::vector<PartDisplacement>& parts,
                         const ViewOptions& options) {
  PictureView v;
  RenderScene& rs = v.scene;
  rs.background = Palette::kBackground;
  const Meshes meshes = AddMeshes(scene, rs);
  std::vector<Eigen::Vector3d> framed;
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& part = scene.parts[i];
    AddObject(rs, meshes.parts[i], part.pose, part.Active() ? Palette::kActive : Palette::kPassive, options.shading);
    Append(framed, Corners(part.WorldBounds()));
  }
  std::vector<Pose> poses = PosesAlong(path, std::max(options.robot_poses, 2));
  if (poses.empty()) poses = {scene.robot.start, scene.robot.goal};
  for (std::size_t k = 0; k < poses.size(); ++k) {
    AddObject(rs, meshes.robot, poses[k], k == 0 ? Palette::kRobot : Palette::kRobotGhost, options.shading);
    Append(framed, Corners(WorldBounds(scene.robot.mesh, poses[k])));
  }
  double diag = Diagonal(framed);
  if (path.size() >= 2) {
    Polyline trace;
    trace.colour = Palette::kTrace;
    trace.radius = 0.003 * diag;
    for (const Configuration& c : path) trace.points.push_back(c.robot.position);
    Append(framed, trace.points);
    rs.polylines.push_back(std::move(trace));
  }
  bool any_arrow = false;
  for (const PartDisplacement& d : parts) {
    if (!d.moved || d.part_index >= scene.parts.size()) continue;
    const Eigen::Vector3d centre = scene.parts[d.part_index].WorldBounds().Centre();
    rs.arrows.push_back(DisplacementArrow(centre, d.displacement_at_max, 0.08 * diag, 0.004 * diag));
    Append(framed, {rs.arrows.back().from, rs.arrows.back().to});
    v.overlay.keep_clear_W.push_back({rs.arrows.back().from, rs.arrows.back().to});
    any_arrow = true;
  }
  v.framed_points_W = framed;
  rs.camera = Frame(framed, -options.overview_from, options, rs.WorldBounds());

  // Labels: the robot at start, then every part.
  v.overlay.labels.push_back({LabelAnchor(scene.robot.mesh, poses.front()), scene.robot.name, "robot, start", Palette::kRobot});
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& part = scene.parts[i];
    std::string detail = part.Active() ? "active, play " + Number(part.play) + " " + UnitsText(scene.units) : "passive";
    for (const PartDisplacement& d : parts)
      if (d.part_index == i && !path.empty())
        detail = d.moved ? "moved " + DisplacementText(d.displacement_at_max, scene.units) : "did not move";
    v.overlay.labels.push_back({LabelAnchor(part.mesh, part.pose), part.name, detail,
                                part.Active() ? Palette::kActive : Colour{0.35, 0.35, 0.38, 1.0}});
  }
  v.overlay.title = scene.name + ": overview";
  v.overlay.subtitle = path.empty() ? "start and goal of the robot (no path)"
                                    : std::to_string(path.size()) + " configurations from start to goal" +
                                          (any_arrow ? "; arrows: largest displacement of each moved part, "
                                                       "lengthened to be visible"
                                                     : "");
  v.overlay.legend = Legend(scene, false, any_arrow, path.size() >= 2, true);
  v.overlay.units = UnitsText(scene.units);
  return v;
}

BindingPose FindBindingPose(const Scene& scene, const Path& path, const PartDisplacement& part,
                            ObstacleInterpolation interpolation) {
  const std::size_t k = part.configuration_at_max;
  BindingPose best{path.at(k).robot, "configuration " + std::to_string(k)};
  const int q = ActiveOrdinal(scene, part.part_index);
  if (q < 0 || path.size() < 2) return best;
  const Part& p = scene.parts[part.part_index];
  const Eigen::Vector3d centre = WorldBounds(p.mesh, Displaced(p, path[k].offsets[q])).Centre();
  const auto distance = [&](const Pose& robot) {
    const Aabb box = WorldBounds(scene.robot.mesh, robot);
    const Eigen::Vector3d nearest = centre.cwiseMax(box.min).cwiseMin(box.max);
    return (nearest - centre).norm() + 1e-6 * (box.Centre() - centre).norm();
  };
  double best_d = distance(best.robot);
  // Every configuration holding the same offset (ties), and the segments that use it.
  std::vector<std::size_t> segments;  // segment i goes from i to i + 1
  const Eigen::Vector3d d = path[k].offsets[q];
  for (std::size_t j = 0; j < path.size(); ++j) {
    if ((path[j].offsets[q] - d).norm() > 1e-9 * (1.0 + d.norm())) continue;
    if (j > 0) segments.push_back(j - 1);
    if (interpolation == ObstacleInterpolation::kLinear && j + 1 < path.size()) segments.push_back(j);
  }
  for (std::size_t i : segments) {
    for (int step = 0; step <= 64; ++step) {
      const Pose robot = Interpolate(path[i], path[i + 1], step / 64.0, ObstacleInterpolation::kLinear).robot;
      const double d = distance(robot);
      if (d < best_d - 1e-12) {
        best_d = d;
        best.robot = robot;
        best.where = step == 0 ? "configuration " + std::to_string(i)
                     : step == 64 ? "configuration " + std::to_string(i + 1)
                                  : "between configurations " + std::to_string(i) + " and " + std::to_string(i + 1);
      }
    }
  }
  return best;
}

PictureView CloseUpView(Renderer& renderer, const Scene& scene, const Path& path, const PartDisplacement& part,
                        ObstacleInterpolation interpolation, const ViewOptions& options) {
  PictureView v;
  RenderScene& rs = v.scene;
  rs.background = Palette::kBackground;
  const Meshes meshes = AddMeshes(scene, rs);
  const int focus_q = ActiveOrdinal(scene, part.part_index);
  if (focus_q < 0 || path.empty() || part.configuration_at_max >= path.size()) {
    std::fprintf(stderr, "nudge: CloseUpView: %s is not an active part of the path\n", part.name.c_str());
    std::abort();
  }
  Configuration c = path[part.configuration_at_max];
  const BindingPose binding = FindBindingPose(scene, path, part, interpolation);
  c.robot = binding.robot;
  const auto active = scene.ActivePartIndices();
  const Part& focus = scene.parts[part.part_index];
  const Eigen::Vector3d d = c.offsets[focus_q];
  const Pose displaced = Displaced(focus, d);

  std::vector<Eigen::Vector3d> framed;
  Append(framed, Corners(WorldBounds(focus.mesh, focus.pose)));
  Append(framed, Corners(WorldBounds(focus.mesh, displaced)));
  Append(framed, Corners(WorldBounds(scene.robot.mesh, c.robot)));
  const double size = Diagonal(framed);

  // The opaque things that can hide the part: the robot and the other active parts.
  const auto add_occluders = [&](RenderScene& target, const Colour& colour) {
    AddObject(target, meshes.robot, c.robot, colour, Shading::kFlat);
    for (std::size_t q = 0; q < active.size(); ++q)
      if (static_cast<int>(q) != focus_q)
        AddObject(target, meshes.parts[active[q]], Displaced(scene.parts[active[q]], c.offsets[q]), colour, Shading::kFlat);
  };

  // Choose the view direction with probe renders.
  const Eigen::Vector3d iso = -options.overview_from.normalized();
  const Eigen::Vector3d u_d = d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
  RenderSettings probe_settings;
  probe_settings.width = 128;
  probe_settings.height = std::max(8, 128 * options.height / std::max(1, options.width));
  probe_settings.samples = 1;
  ViewOptions probe_options = options;
  probe_options.width = probe_settings.width;
  probe_options.height = probe_settings.height;
  Aabb everything = WorldBounds(scene.robot.mesh, c.robot);
  for (const Part& p : scene.parts) {
    everything.Extend(p.WorldBounds());
    everything.Extend(WorldBounds(p.mesh, Displaced(p, d)));
  }
  Eigen::Vector3d best_view = iso;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Eigen::Vector3d view = Eigen::Vector3d(x, y, z).normalized();
        RenderScene probe;
        probe.meshes = rs.meshes;
        probe.background = {1, 1, 1, 1};
        probe.camera = Frame(framed, view, probe_options, everything);
        RenderScene solo = probe;
        AddObject(solo, meshes.parts[part.part_index], displaced, {1, 0, 0, 1}, Shading::kFlat);
        const int solo_px = CountPixels(renderer.Render(solo, probe_settings), 0);
        add_occluders(probe, {0, 0, 1, 1});
        AddObject(probe, meshes.parts[part.part_index], displaced, {1, 0, 0, 1}, Shading::kFlat);
        const int red = CountPixels(renderer.Render(probe, probe_settings), 0);
        // Behind a translucent passive part a pixel counts half.
        for (std::size_t i = 0; i < scene.parts.size(); ++i)
          if (!scene.parts[i].Active()) AddObject(probe, meshes.parts[i], scene.parts[i].pose, {0, 0, 1, 1}, Shading::kFlat);
        const int red_clear = CountPixels(renderer.Render(probe, probe_settings), 0);
        const double seen = 0.5 * (red + red_clear) / std::max(solo_px, 1);
        // Visible, the displacement across the view, and oblique rather than along an axis
        // (which shows boxes as flat rectangles), from above rather than below, the
        // overview's direction breaking ties.
        const int axes = (x != 0) + (y != 0) + (z != 0);
        const double score = seen * (1.0 - 0.6 * std::abs(view.dot(u_d))) + 0.08 * (axes - 1) +
                             0.1 * view.dot(iso) + (view.z() < 0.0 ? 0.1 : 0.0);
        if (score > best_score + 1e-12) {
          best_score = score;
          best_view = view;
        }
      }

  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& p = scene.parts[i];
    if (!p.Active()) AddObject(rs, meshes.parts[i], p.pose, kPassiveContext, options.shading);
  }
  for (std::size_t q = 0; q < active.size(); ++q)
    AddObject(rs, meshes.parts[active[q]], Displaced(scene.parts[active[q]], c.offsets[q]), Palette::kActive,
              options.shading);
  if (d.norm() > 0.0)
    AddObject(rs, meshes.parts[part.part_index], focus.pose, Palette::kActiveGhost, options.shading, true);
  AddObject(rs, meshes.robot, c.robot, Palette::kRobot, options.shading);
  const Eigen::Vector3d from = WorldBounds(focus.mesh, focus.pose).Centre();
  if (d.norm() > 0.0) rs.arrows.push_back(DisplacementArrow(from, d, 0.12 * size, 0.008 * size));
  for (const Arrow& a : rs.arrows) v.overlay.keep_clear_W.push_back({a.from, a.to});
  v.framed_points_W = framed;
  rs.camera = Frame(framed, best_view, options, everything);

  v.overlay.labels.push_back({LabelAnchor(focus.mesh, displaced), focus.name,
                              "moved " + DisplacementText(d, scene.units) + " (play " + Number(focus.play) + " " +
                                  UnitsText(scene.units) + ")",
                              Palette::kActive});
  v.overlay.labels.push_back({LabelAnchor(scene.robot.mesh, c.robot), scene.robot.name,
                              "robot " + (binding.where.rfind("between", 0) == 0 ? "" : std::string("at ")) + binding.where + " (path: 0 to " + std::to_string(path.size() - 1) + ")",
                              Palette::kRobot});
  v.overlay.title = scene.name + ": " + focus.name + " at its largest displacement";
  v.overlay.subtitle = focus.name + " must move " + DisplacementText(d, scene.units) +
                       " for the robot to pass; the arrow is at least 12% of the view long";
  v.overlay.legend = Legend(scene, d.norm() > 0.0, d.norm() > 0.0, false, false);
  v.overlay.units = UnitsText(scene.units);
  return v;
}

PictureView ConfigurationView(const Scene& scene, const Configuration& configuration, const std::string& title,
                              const ViewOptions& options) {
  const auto active = scene.ActivePartIndices();
  if (configuration.offsets.size() != active.size()) {
    std::fprintf(stderr, "nudge: ConfigurationView: %zu offsets for %zu active parts\n",
                 configuration.offsets.size(), active.size());
    std::abort();
  }
  PictureView v;
  RenderScene& rs = v.scene;
  rs.background = Palette::kBackground;
  const Meshes meshes = AddMeshes(scene, rs);
  std::vector<Eigen::Vector3d> framed;
  bool any_displaced = false;
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& p = scene.parts[i];
    Append(framed, Corners(p.WorldBounds()));
    const int q = ActiveOrdinal(scene, i);
    if (q < 0) {
      AddObject(rs, meshes.parts[i], p.pose, Palette::kPassive, options.shading);
      continue;
    }
    const Eigen::Vector3d& d = configuration.offsets[q];
    AddObject(rs, meshes.parts[i], Displaced(p, d), Palette::kActive, options.shading);
    Append(framed, Corners(WorldBounds(p.mesh, Displaced(p, d))));
    if (d.norm() > 0.0) {
      AddObject(rs, meshes.parts[i], p.pose, Palette::kActiveGhost, options.shading, true);
      any_displaced = true;
    }
  }
  AddObject(rs, meshes.robot, configuration.robot, Palette::kRobot, options.shading);
  Append(framed, Corners(WorldBounds(scene.robot.mesh, configuration.robot)));
  const double diag = Diagonal(framed);
  for (std::size_t q = 0; q < active.size(); ++q) {
    const Eigen::Vector3d& d = configuration.offsets[q];
    if (d.norm() > 0.0)
      rs.arrows.push_back(DisplacementArrow(scene.parts[active[q]].WorldBounds().Centre(), d, 0.06 * diag, 0.004 * diag));
  }
  for (const Arrow& a : rs.arrows) {
    Append(framed, {a.from, a.to});
    v.overlay.keep_clear_W.push_back({a.from, a.to});
  }
  v.framed_points_W = framed;
  rs.camera = Frame(framed, -options.overview_from, options, rs.WorldBounds());

  v.overlay.labels.push_back({LabelAnchor(scene.robot.mesh, configuration.robot), scene.robot.name, "robot",
                              Palette::kRobot});
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& p = scene.parts[i];
    const int q = ActiveOrdinal(scene, i);
    const Pose pose = q < 0 ? p.pose : Displaced(p, configuration.offsets[q]);
    v.overlay.labels.push_back({LabelAnchor(p.mesh, pose), p.name,
                                q < 0 ? "passive" : DisplacementText(configuration.offsets[q], scene.units),
                                q < 0 ? Colour{0.35, 0.35, 0.38, 1.0} : Palette::kActive});
  }
  v.overlay.title = title;
  v.overlay.legend = Legend(scene, any_displaced, any_displaced, false, false);
  v.overlay.units = UnitsText(scene.units);
  return v;
}

}  // namespace nudge::render

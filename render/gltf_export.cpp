#include "render/gltf_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <type_traits>
#include <sstream>
#include <utility>

#include <tiny_gltf.h>

#include "core/path/path_timing.h"
#include "core/util/demand.h"
#include "render/colour.h"
#include "render/mesh_clustering.h"

namespace nudge::render {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kUint = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

/// Throws StopRequested once `stop` is reached, asked every 65,536th `i`.
void PollExportStop(std::size_t i, const StopSignal& stop) {
  if ((i & 0xffff) == 0xffff) stop.ThrowIfStopped();
}

/// The model under construction with its one binary buffer.
class ModelBuilder {
 public:
  explicit ModelBuilder(StopSignal stop) : stop_(std::move(stop)) {
    model_.asset.version = "2.0";
    model_.asset.generator = std::string("nudge ") + NUDGE_VERSION;
    model_.buffers.emplace_back();
  }

  /// An accessor over `values` (floats or uint32), `count` elements of `type`.
  template <typename T>
  int Accessor(const std::vector<T>& values, int type, int components, int target,
               const std::vector<double>& min = {}, const std::vector<double>& max = {}) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);  // every view 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
    accessor.componentType = std::is_same_v<T, float> ? kFloat : kUint;
    accessor.count = values.size() / components;
    accessor.type = type;
    accessor.minValues = min;
    accessor.maxValues = max;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  int Material(const std::string& name, const Colour& c) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, c.a};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.8;
    m.doubleSided = true;
    m.alphaMode = c.a < 1.0 ? "BLEND" : "OPAQUE";
    model_.materials.push_back(m);
    return static_cast<int>(model_.materials.size() - 1);
  }

  /// A mesh of one primitive; `mesh` must have a triangle.
  int Mesh(const std::string& name, const TriangleMesh& mesh, int material) {
    std::vector<float> positions;
    positions.reserve(3 * mesh.vertices.size());
    std::vector<double> min(3, std::numeric_limits<double>::infinity()), max(3, -min[0]);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      PollExportStop(i, stop_);
      const Eigen::Vector3d& v = mesh.vertices[i];
      for (int a = 0; a < 3; ++a) {
        const auto f = static_cast<float>(v[a]);
        positions.push_back(f);
        min[a] = std::min<double>(min[a], f);
        max[a] = std::max<double>(max[a], f);
      }
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      PollExportStop(i, stop_);
      indices.insert(indices.end(), mesh.triangles[i].begin(), mesh.triangles[i].end());
    }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = material;
    primitive.attributes["POSITION"] =
        Accessor(positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, min, max);
    primitive.indices = Accessor(indices, TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(primitive);
    model_.meshes.push_back(m);
    return static_cast<int>(model_.meshes.size() - 1);
  }

  tinygltf::Model& Model() { return model_; }

 private:
  StopSignal stop_;
  tinygltf::Model model_;
};

/// Key times as floats, each above the one before (a segment shorter than a float's step
/// at 10 s, about 1e-6 s, would otherwise repeat a time, which glTF forbids).
std::vector<float> KeyTimes(const std::vector<double>& times) {
  std::vector<float> keys;
  for (const double t : times) {
    float f = static_cast<float>(t);
    if (!keys.empty() && f <= keys.back()) f = std::nextafter(keys.back(), std::numeric_limits<float>::infinity());
    keys.push_back(f);
  }
  return keys;
}

std::vector<double> Translation(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
std::vector<double> Rotation(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

void AddChannel(tinygltf::Animation& animation, int node, const std::string& path, int input, int output,
                const std::string& interpolation) {
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = interpolation;
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size() - 1);
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
}

}  // namespace

std::string PathGlb(const Scene& scene, const Path& path, ObstacleInterpolation mode,
                    const GltfExportOptions& options, GltfExportStats* stats) {
  const std::vector<std::size_t> active = scene.ActivePartIndices();
  for (const Configuration& c : path) NUDGE_DEMAND(c.offsets.size() == active.size(), "one offset per active part");
  GltfExportStats counted;
  std::vector<const Body*> bodies = {&scene.robot};
  for (const Part& p : scene.parts) bodies.push_back(&p);
  for (const Body* b : bodies) counted.triangles_in += b->mesh.TriangleCount();

  const StopSignal& stop = options.stop;
  stop.ThrowIfStopped();
  ModelBuilder builder(stop);
  // One material per role, made when a body first needs it (a scene without passive parts
  // has no unused material, which validators point out).
  int robot_material = -1, active_material = -1, passive_material = -1;
  const auto material_of = [&](int& made, const char* name, const Colour& colour) {
    if (made < 0) made = builder.Material(name, colour);
    return made;
  };
  // A passive part with a colour of its own (the scene's `color`) gets a material of that
  // colour, one per distinct colour.
  std::map<std::array<double, 3>, int> own_material;
  const auto passive_material_of = [&](const Part& p) {
    if (!p.color) return material_of(passive_material, "passive part", Palette::kPassive);
    const auto [it, made] = own_material.try_emplace({p.color->x(), p.color->y(), p.color->z()}, -1);
    if (made) it->second = builder.Material("passive part, own colour", PassiveColour(p.color));
    return it->second;
  };
  tinygltf::Model& model = builder.Model();
  tinygltf::Node root;
  root.name = "world (z up)";
  root.rotation = Rotation(Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())));
  model.nodes.push_back(root);

  const Configuration start = path.empty() ? Configuration{scene.robot.start, std::vector<Eigen::Vector3d>(
                                                                                  active.size(), Eigen::Vector3d::Zero())}
                                           : path.front();
  std::vector<int> part_node(scene.parts.size(), -1);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    stop.ThrowIfStopped();
    const Body& body = *bodies[b];
    const bool is_robot = b == 0;
    const Part* part = is_robot ? nullptr : &scene.parts[b - 1];
    const std::size_t share = std::max<std::size_t>(
        1000, static_cast<std::size_t>(static_cast<double>(options.triangle_budget) *
                                       static_cast<double>(body.mesh.TriangleCount()) /
                                       static_cast<double>(std::max<std::size_t>(counted.triangles_in, 1))));
    const bool over = counted.triangles_in > options.triangle_budget && body.mesh.TriangleCount() > share;
    const ClusteredMesh shown = over ? ClusterToTriangleCount(body.mesh, share, stop) : ClusteredMesh{body.mesh, 0.0};
    counted.triangles_out += shown.mesh.TriangleCount();
    tinygltf::Node node;
    node.name = body.name;
    if (!shown.mesh.Empty())
      node.mesh = builder.Mesh(body.name, shown.mesh,
                               is_robot         ? material_of(robot_material, "robot", Palette::kRobot)
                               : part->Active() ? material_of(active_material, "active part", Palette::kActive)
                                                : passive_material_of(*part));
    tinygltf::Value::Object extras;
    extras["nudge_role"] = tinygltf::Value(std::string(is_robot ? "robot" : part->Active() ? "active" : "passive"));
    if (part != nullptr) extras["play"] = tinygltf::Value(part->play);
    if (over) {
      counted.simplified.push_back(body.name);
      extras["simplified_from"] = tinygltf::Value(static_cast<int>(body.mesh.TriangleCount()));
      extras["cluster_cell"] = tinygltf::Value(shown.cell);
    }
    node.extras = tinygltf::Value(extras);
    if (is_robot) {
      node.translation = Translation(start.robot.position);
      node.rotation = Rotation(start.robot.rotation);
    } else {
      Eigen::Vector3d p = part->pose.position;
      for (std::size_t k = 0; k < active.size(); ++k)
        if (active[k] == b - 1) p += start.offsets[k];
      node.translation = Translation(p);
      node.rotation = Rotation(part->pose.rotation);
      part_node[b - 1] = static_cast<int>(model.nodes.size());
    }
    model.nodes.push_back(node);
    model.nodes[0].children.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  tinygltf::Scene gltf_scene;
  gltf_scene.name = scene.name;
  gltf_scene.nodes = {0};
  model.scenes.push_back(gltf_scene);
  model.defaultScene = 0;

  if (path.size() >= 2) {
    const std::vector<double> times = PathTimes(path, scene.robot.BoundingRadius(), mode);
    const std::vector<float> key_times = KeyTimes(times);
    const int input =
        builder.Accessor(key_times, TINYGLTF_TYPE_SCALAR, 1, 0, {key_times.front()}, {key_times.back()});
    std::vector<float> translations, rotations;
    Eigen::Quaterniond previous = path.front().robot.rotation;
    for (std::size_t i = 0; i < path.size(); ++i) {
      PollExportStop(i, stop);
      const Configuration& c = path[i];
      for (int a = 0; a < 3; ++a) translations.push_back(static_cast<float>(c.robot.position[a]));
      Eigen::Quaterniond q = c.robot.rotation;
      if (q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();
      previous = q;
      for (const double v : Rotation(q)) rotations.push_back(static_cast<float>(v));
    }
    tinygltf::Animation animation;
    animation.name = "path";
    AddChannel(animation, 1, "translation", input, builder.Accessor(translations, TINYGLTF_TYPE_VEC3, 3, 0),
               "LINEAR");
    AddChannel(animation, 1, "rotation", input, builder.Accessor(rotations, TINYGLTF_TYPE_VEC4, 4, 0), "LINEAR");
    // Teleportation: a key at 0 with the first offsets, then each segment's end offsets a
    // thousandth of the segment into it, then the last offsets at the end.
    int step_input = input;
    if (mode == ObstacleInterpolation::kTeleport) {
      std::vector<double> jumps = {times.front()};
      for (std::size_t i = 0; i + 1 < times.size(); ++i) jumps.push_back(times[i] + 1e-3 * (times[i + 1] - times[i]));
      jumps.push_back(times.back());
      const std::vector<float> step_times = KeyTimes(jumps);
      step_input =
          builder.Accessor(step_times, TINYGLTF_TYPE_SCALAR, 1, 0, {step_times.front()}, {step_times.back()});
    }
    for (std::size_t k = 0; k < active.size(); ++k) {
      const Eigen::Vector3d& origin = scene.parts[active[k]].pose.position;
      std::vector<float> values;
      const auto add = [&](const Configuration& c) {
        for (int a = 0; a < 3; ++a) values.push_back(static_cast<float>(origin[a] + c.offsets[k][a]));
      };
      if (mode == ObstacleInterpolation::kTeleport) {
        add(path.front());
        for (std::size_t i = 1; i < path.size(); ++i) add(path[i]);
        add(path.back());
      } else {
        for (const Configuration& c : path) add(c);
      }
      AddChannel(animation, part_node[active[k]], "translation", step_input,
                 builder.Accessor(values, TINYGLTF_TYPE_VEC3, 3, 0),
                 mode == ObstacleInterpolation::kTeleport ? "STEP" : "LINEAR");
    }
    model.animations.push_back(animation);
  }
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

  stop.ThrowIfStopped();  // the serialisation: about 50 ms for a 10 MB file, not polled
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  NUDGE_DEMAND(writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true),
               "tinygltf writes to a string stream");
  if (stats != nullptr) *stats = counted;
  return out.str();
}

}  // namespace nudge::render

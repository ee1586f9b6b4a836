#pragma once
// Reading a path.glb back for the tests (tests/render, tests/tools): the model through
// tinygltf, a node by name, and an animation channel's value at a time, interpolated as the
// glTF 2.0 specification says (LINEAR: lerp, slerp for rotations; STEP: the last key at or
// before the time), independently of nudge's own interpolation.

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

namespace nudge::test {

inline tinygltf::Model LoadGlb(const std::string& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(warn, "");
  return model;
}

inline int NodeNamed(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The floats of an accessor (tightly packed, as nudge writes them).
inline std::vector<float> Floats(const tinygltf::Model& model, int accessor) {
  const tinygltf::Accessor& a = model.accessors.at(accessor);
  const tinygltf::BufferView& v = model.bufferViews.at(a.bufferView);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::size_t n = a.count * static_cast<std::size_t>(tinygltf::GetNumComponentsInType(a.type));
  std::vector<float> out(n);
  std::memcpy(out.data(), model.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset, n * sizeof(float));
  return out;
}

/// The channel of `animation` that animates `path` ("translation", "rotation") of `node`.
inline const tinygltf::AnimationChannel* ChannelOf(const tinygltf::Animation& animation, int node,
                                                   const std::string& path) {
  for (const auto& c : animation.channels)
    if (c.target_node == node && c.target_path == path) return &c;
  return nullptr;
}

/// The channel's value at time t (clamped to its keys).
inline std::vector<double> SampleChannel(const tinygltf::Model& model, const tinygltf::Animation& animation,
                                         const tinygltf::AnimationChannel& channel, double t) {
  const tinygltf::AnimationSampler& s = animation.samplers.at(channel.sampler);
  const std::vector<float> times = Floats(model, s.input);
  const std::vector<float> values = Floats(model, s.output);
  const std::size_t width = values.size() / times.size();
  const auto key = [&](std::size_t k) {
    return std::vector<double>(values.begin() + k * width, values.begin() + (k + 1) * width);
  };
  if (t <= times.front()) return key(0);
  if (t >= times.back()) return key(times.size() - 1);
  const std::size_t k = std::upper_bound(times.begin(), times.end(), static_cast<float>(t)) - times.begin() - 1;
  if (s.interpolation == "STEP") return key(k);
  const double u = (t - times[k]) / (times[k + 1] - times[k]);
  const std::vector<double> a = key(k), b = key(k + 1);
  if (channel.target_path == "rotation") {
    const Eigen::Quaterniond qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
    const Eigen::Quaterniond q = qa.slerp(u, qb);
    return {q.x(), q.y(), q.z(), q.w()};
  }
  std::vector<double> out(width);
  for (std::size_t i = 0; i < width; ++i) out[i] = a[i] + u * (b[i] - a[i]);
  return out;
}

}  // namespace nudge::test

#include "render/gl_scene_drawer.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <unordered_map>
#include <map>
#include <utility>
#include <vector>

#include <stdexcept>

#include "core/scene/scene.h"
#include "core/util/demand.h"
#include "render/gl_api.h"
#include "render/tessellation.h"

namespace nudge::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 model_view;
uniform mat4 projection;
uniform vec3 section_min;
uniform vec3 section_max;
out vec3 n_V;
out vec3 p_V;
void main() {
  vec3 p_W = (model * vec4(position, 1.0)).xyz;
  gl_ClipDistance[0] = p_W.x - section_min.x;
  gl_ClipDistance[1] = p_W.y - section_min.y;
  gl_ClipDistance[2] = p_W.z - section_min.z;
  gl_ClipDistance[3] = section_max.x - p_W.x;
  gl_ClipDistance[4] = section_max.y - p_W.y;
  gl_ClipDistance[5] = section_max.z - p_W.z;
  vec4 p = model_view * vec4(position, 1.0);
  p_V = p.xyz;
  n_V = mat3(model_view) * normal;  // rigid poses: no inverse transpose needed
  gl_Position = projection * p;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 n_V;
in vec3 p_V;
uniform vec4 colour;
uniform int ortho;
out vec4 frag;
void main() {
  vec3 v = ortho == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-p_V);
  vec3 n = length(n_V) > 1e-20 ? normalize(n_V) : v;
  if (dot(n, v) < 0.0) n = -n;
  vec3 key = normalize(vec3(-0.35, 0.55, 1.0));
  vec3 fill = normalize(vec3(0.7, -0.3, 0.6));
  float diffuse = 0.32 + 0.58 * max(dot(n, key), 0.0) + 0.18 * max(dot(n, fill), 0.0);
  float specular = 0.15 * pow(max(dot(n, normalize(key + v)), 0.0), 40.0);
  frag = vec4(min(colour.rgb * diffuse + vec3(specular), vec3(1.0)), colour.a);
}
)";


GLuint Compile(const GlApi& gl, GLenum kind, const char* source) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  const auto compile_log = [&] {
    char log[4096];
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    return std::string("renderer: shader does not compile: ") + log;
  };
  NUDGE_DEMAND(ok, compile_log());
  return shader;
}

void ToFloat(const Eigen::Matrix4d& m, float out[16]) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));  // column-major
}

struct Buffer {
  GLuint vao = 0, vbo = 0;
  GLsizei vertices = 0;
};

struct DrawItem {
  std::size_t buffer = 0;
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  Colour colour;
  double depth = 0.0;  // of its box centre along the view
};

// A framebuffer object with colour and depth renderbuffers.
struct Target {
  GLuint fbo = 0, colour = 0, depth = 0;
};

Target MakeTarget(const GlApi& gl, int width, int height, int samples) {
  Target t;
  gl.GenFramebuffers(1, &t.fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  gl.GenRenderbuffers(1, &t.colour);
  gl.BindRenderbuffer(GL_RENDERBUFFER, t.colour);
  if (samples > 1)
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  else
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
  gl.GenRenderbuffers(1, &t.depth);
  gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth);
  if (samples > 1)
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  else
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  NUDGE_DEMAND(status == GL_FRAMEBUFFER_COMPLETE,
               "renderer: framebuffer incomplete, status " + std::to_string(status));
  return t;
}

void FreeTarget(const GlApi& gl, Target& t) {
  gl.DeleteRenderbuffers(1, &t.colour);
  gl.DeleteRenderbuffers(1, &t.depth);
  gl.DeleteFramebuffers(1, &t.fbo);
}

// A mesh's identity for the upload cache: a hash of its whole content (every vertex
// coordinate's bits and every index) with its sizes, and how it is shaded.
struct MeshKey {
  std::uint64_t hash = 0;
  std::size_t vertices = 0, triangles = 0;
  Shading shading = Shading::kFlat;
  double crease = 0.0;  // 0 for flat shading
  bool operator==(const MeshKey& o) const {
    return hash == o.hash && vertices == o.vertices && triangles == o.triangles && shading == o.shading &&
           crease == o.crease;
  }
};

struct MeshKeyHash {
  std::size_t operator()(const MeshKey& k) const { return static_cast<std::size_t>(k.hash); }
};

std::uint64_t Mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}

MeshKey KeyOf(const TriangleMesh& mesh, Shading shading, double crease) {
  MeshKey k;
  k.vertices = mesh.vertices.size();
  k.triangles = mesh.triangles.size();
  k.shading = shading;
  k.crease = shading == Shading::kSmooth ? crease : 0.0;
  std::uint64_t h = 0x243f6a8885a308d3ull;
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (int i = 0; i < 3; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, &v[i], sizeof bits);
      h = Mix(h, bits);
    }
  for (const auto& t : mesh.triangles)
    h = Mix(h, (static_cast<std::uint64_t>(t[0]) << 32 | t[1]) ^ (static_cast<std::uint64_t>(t[2]) << 17));
  k.hash = h;
  return k;
}

// Uploaded meshes stay on the GPU side up to this many bytes of vertex data (least
// recently used ones go first).
constexpr std::size_t kCacheBytes = std::size_t{384} << 20;

}  // namespace

struct GlSceneDrawer::Impl {
  GlApi gl;
  GLuint program = 0;
  GLint u_model = -1, u_model_view = -1, u_projection = -1, u_colour = -1, u_ortho = -1, u_section_min = -1,
        u_section_max = -1;

  struct CachedMesh {
    Buffer buffer;
    std::size_t bytes = 0;
    std::uint64_t last_use = 0;
  };
  std::unordered_map<MeshKey, CachedMesh, MeshKeyHash> cache;
  std::size_t cache_bytes = 0;
  std::uint64_t draw_count = 0;
  // The framebuffers of the last draw, reused while the size and samples stay the same.
  Target draw_target, resolve_target;
  int target_width = 0, target_height = 0, target_samples = 0;

  Image Draw(const RenderScene& scene, int width, int height, int samples);
  Buffer Upload(const std::vector<float>& data) const;
  void FreeBuffer(Buffer& b) const {
    gl.DeleteBuffers(1, &b.vbo);
    gl.DeleteVertexArrays(1, &b.vao);
  }
  void ReleaseMeshes() {
    for (auto& [key, entry] : cache) FreeBuffer(entry.buffer);
    cache.clear();
    cache_bytes = 0;
  }
  void ReleaseTargets() {
    if (target_samples > 1) FreeTarget(gl, resolve_target);
    if (target_samples > 0) FreeTarget(gl, draw_target);
    target_width = target_height = target_samples = 0;
  }
  void Evict() {
    while (cache_bytes > kCacheBytes) {
      auto oldest = cache.end();
      for (auto it = cache.begin(); it != cache.end(); ++it)
        if (it->second.last_use < draw_count && (oldest == cache.end() || it->second.last_use < oldest->second.last_use))
          oldest = it;
      if (oldest == cache.end()) return;  // everything is in use by this draw
      FreeBuffer(oldest->second.buffer);
      cache_bytes -= oldest->second.bytes;
      cache.erase(oldest);
    }
  }
  std::string Text(GLenum name) const {
    const GLubyte* s = gl.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  }
  int Integer(GLenum name) const {
    GLint v = 0;
    gl.GetIntegerv(name, &v);
    return v;
  }
};

Buffer GlSceneDrawer::Impl::Upload(const std::vector<float>& data) const {
  Buffer b;
  gl.GenVertexArrays(1, &b.vao);
  gl.BindVertexArray(b.vao);
  gl.GenBuffers(1, &b.vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, b.vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  b.vertices = static_cast<GLsizei>(data.size() / 6);
  return b;
}

GlSceneDrawer::GlSceneDrawer(GetProcFunction get_proc) : impl_(std::make_unique<Impl>()) {
  if (const std::string missing = LoadGlApi(get_proc, &impl_->gl); !missing.empty())
    throw std::runtime_error("the GL library lacks " + missing);
  const GlApi& gl_ = impl_->gl;
  GLuint& program_ = impl_->program;
  const GLuint vs = Compile(gl_, GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = Compile(gl_, GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  GLint ok = 0;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  const auto link_log = [&] {
    char log[4096];
    gl_.GetProgramInfoLog(program_, sizeof log, nullptr, log);
    return std::string("renderer: shaders do not link: ") + log;
  };
  NUDGE_DEMAND(ok, link_log());
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  impl_->u_model = gl_.GetUniformLocation(program_, "model");
  impl_->u_model_view = gl_.GetUniformLocation(program_, "model_view");
  impl_->u_section_min = gl_.GetUniformLocation(program_, "section_min");
  impl_->u_section_max = gl_.GetUniformLocation(program_, "section_max");
  impl_->u_projection = gl_.GetUniformLocation(program_, "projection");
  impl_->u_colour = gl_.GetUniformLocation(program_, "colour");
  impl_->u_ortho = gl_.GetUniformLocation(program_, "ortho");
}

GlSceneDrawer::~GlSceneDrawer() {
  impl_->ReleaseMeshes();
  impl_->ReleaseTargets();
  impl_->gl.DeleteProgram(impl_->program);
}

void GlSceneDrawer::ReleaseMeshes() { impl_->ReleaseMeshes(); }
std::size_t GlSceneDrawer::CachedMeshes() const { return impl_->cache.size(); }

Image GlSceneDrawer::Draw(const RenderScene& scene, int width, int height, int samples) {
  return impl_->Draw(scene, width, height, samples);
}
std::string GlSceneDrawer::Renderer() const { return impl_->Text(GL_RENDERER); }
std::string GlSceneDrawer::Version() const { return impl_->Text(GL_VERSION); }
int GlSceneDrawer::MaxImageSize() const { return std::min(impl_->Integer(GL_MAX_RENDERBUFFER_SIZE), 16384); }
int GlSceneDrawer::MaxSamples() const { return std::max(impl_->Integer(GL_MAX_SAMPLES), 1); }

Image GlSceneDrawer::Impl::Draw(const RenderScene& scene, int width, int height, int samples) {
  const GlApi& gl_ = gl;
  const GLuint program_ = program;
  const GLint u_model_view_ = u_model_view, u_projection_ = u_projection, u_colour_ = u_colour,
              u_ortho_ = u_ortho;
  const Camera& camera = scene.camera;
  const Eigen::Vector3d forward = camera.Forward();

  ++draw_count;
  // Meshes come from the cache (uploaded on first use); arrows and tubes get a buffer
  // each, freed after the draw.
  std::vector<Buffer> buffers;
  std::vector<bool> temporary;
  const auto upload = [&](const std::vector<float>& data) {
    buffers.push_back(Upload(data));
    temporary.push_back(true);
    return buffers.size() - 1;
  };
  const auto cached = [&](const TriangleMesh& mesh, Shading shading) {
    const MeshKey key = KeyOf(mesh, shading, scene.crease_angle_deg);
    auto it = cache.find(key);
    if (it == cache.end()) {
      const std::vector<float> data = ShadedVertices(mesh, shading, scene.crease_angle_deg);
      CachedMesh entry;
      entry.buffer = Upload(data);
      entry.bytes = data.size() * sizeof(float);
      cache_bytes += entry.bytes;
      it = cache.emplace(key, entry).first;
    }
    it->second.last_use = draw_count;
    buffers.push_back(it->second.buffer);
    temporary.push_back(false);
    return buffers.size() - 1;
  };

  std::vector<DrawItem> opaque, translucent, on_top;
  const auto add = [&](std::size_t buffer, const Pose& pose, const Aabb& box, const Colour& colour,
                       bool top = false) {
    if (colour.a <= 0.0) return;
    DrawItem item;
    item.buffer = buffer;
    item.model = pose.ToIsometry().matrix();
    item.colour = colour;
    item.depth = box.Empty() ? 0.0 : (box.Centre() - camera.eye).dot(forward);
    (top ? on_top : colour.a < 1.0 ? translucent : opaque).push_back(item);
  };

  std::map<std::pair<std::size_t, Shading>, std::size_t> used;
  for (const RenderObject& o : scene.objects) {
    const TriangleMesh& mesh = scene.meshes[o.mesh];
    if (mesh.Empty() || o.colour.a <= 0.0) continue;
    const auto key = std::make_pair(o.mesh, o.shading);
    auto it = used.find(key);
    if (it == used.end()) it = used.emplace(key, cached(mesh, o.shading)).first;
    add(it->second, o.pose, WorldBounds(mesh, o.pose), o.colour, o.on_top);
  }
  for (const Arrow& a : scene.arrows) {
    const TriangleMesh mesh = ArrowMesh(a.from, a.to, a.radius);
    if (!mesh.Empty())
      add(upload(ShadedVertices(mesh, Shading::kSmooth, 60.0)), Pose{}, mesh.Bounds(), a.colour, a.on_top);
  }
  for (const Polyline& l : scene.polylines) {
    const TriangleMesh mesh = TubeMesh(l.points, l.radius);
    if (!mesh.Empty()) add(upload(ShadedVertices(mesh, Shading::kSmooth, 60.0)), Pose{}, mesh.Bounds(), l.colour);
  }
  std::stable_sort(translucent.begin(), translucent.end(),
                   [](const DrawItem& a, const DrawItem& b) { return a.depth > b.depth; });

  GLint max_samples = 1;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  if (width != target_width || height != target_height || samples != target_samples) {
    ReleaseTargets();
    draw_target = MakeTarget(gl_, width, height, samples);
    resolve_target = samples > 1 ? MakeTarget(gl_, width, height, 1) : draw_target;
    target_width = width, target_height = height, target_samples = samples;
  }
  const Target& draw = draw_target;
  const Target& resolve = resolve_target;

  gl_.BindFramebuffer(GL_FRAMEBUFFER, draw.fbo);
  gl_.Viewport(0, 0, width, height);
  const Colour& bg = scene.background;
  gl_.ClearColor(static_cast<float>(bg.r), static_cast<float>(bg.g), static_cast<float>(bg.b), 1.0f);
  gl_.DepthMask(GL_TRUE);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  if (samples > 1) gl_.Enable(GL_MULTISAMPLE);

  gl_.UseProgram(program_);
  float m[16];
  ToFloat(camera.ProjectionMatrix(static_cast<double>(width) / height), m);
  gl_.UniformMatrix4fv(u_projection_, 1, GL_FALSE, m);
  gl_.Uniform1i(u_ortho_, camera.projection == Projection::kOrthographic ? 1 : 0);
  const Aabb section = scene.section ? *scene.section : Aabb{};
  for (int i = 0; i < 6; ++i) {
    if (scene.section) gl_.Enable(GL_CLIP_DISTANCE0 + i);
    else gl_.Disable(GL_CLIP_DISTANCE0 + i);
  }
  // Without a section the planes sit far outside everything (and are disabled too).
  const float lo[3] = {scene.section ? static_cast<float>(section.min.x()) : -3e38f,
                       scene.section ? static_cast<float>(section.min.y()) : -3e38f,
                       scene.section ? static_cast<float>(section.min.z()) : -3e38f};
  const float hi[3] = {scene.section ? static_cast<float>(section.max.x()) : 3e38f,
                       scene.section ? static_cast<float>(section.max.y()) : 3e38f,
                       scene.section ? static_cast<float>(section.max.z()) : 3e38f};
  gl_.Uniform3f(u_section_min, lo[0], lo[1], lo[2]);
  gl_.Uniform3f(u_section_max, hi[0], hi[1], hi[2]);
  const Eigen::Matrix4d view = camera.ViewMatrix();
  const auto draw_item = [&](const DrawItem& item) {
    ToFloat(item.model, m);
    gl_.UniformMatrix4fv(u_model, 1, GL_FALSE, m);
    ToFloat(view * item.model, m);
    gl_.UniformMatrix4fv(u_model_view_, 1, GL_FALSE, m);
    gl_.Uniform4f(u_colour_, static_cast<float>(item.colour.r), static_cast<float>(item.colour.g),
                  static_cast<float>(item.colour.b), static_cast<float>(item.colour.a));
    gl_.BindVertexArray(buffers[item.buffer].vao);
    gl_.DrawArrays(GL_TRIANGLES, 0, buffers[item.buffer].vertices);
  };

  gl_.Disable(GL_BLEND);
  gl_.Disable(GL_CULL_FACE);
  for (const DrawItem& item : opaque) draw_item(item);

  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.DepthMask(GL_FALSE);
  gl_.Enable(GL_CULL_FACE);
  for (const DrawItem& item : translucent) {
    gl_.CullFace(GL_FRONT);
    draw_item(item);
    gl_.CullFace(GL_BACK);
    draw_item(item);
  }
  gl_.Disable(GL_CULL_FACE);
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_BLEND);
  if (!on_top.empty()) {
    // Among themselves the on-top items keep depth order: clear depth, then opaque ones,
    // then translucent ones back to front, as above.
    gl_.Clear(GL_DEPTH_BUFFER_BIT);
    std::vector<DrawItem> top_translucent;
    for (const DrawItem& item : on_top) {
      if (item.colour.a < 1.0) top_translucent.push_back(item);
      else draw_item(item);
    }
    std::stable_sort(top_translucent.begin(), top_translucent.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.depth > b.depth; });
    gl_.Enable(GL_BLEND);
    gl_.DepthMask(GL_FALSE);
    gl_.Enable(GL_CULL_FACE);
    for (const DrawItem& item : top_translucent) {
      gl_.CullFace(GL_FRONT);
      draw_item(item);
      gl_.CullFace(GL_BACK);
      draw_item(item);
    }
    gl_.Disable(GL_CULL_FACE);
    gl_.DepthMask(GL_TRUE);
    gl_.Disable(GL_BLEND);
  }

  if (samples > 1) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw.fbo);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve.fbo);
    gl_.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve.fbo);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image(width, height);
  std::vector<std::uint8_t> rows(image.rgba.size());
  gl_.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom
    std::copy_n(&rows[static_cast<std::size_t>(height - 1 - y) * stride], stride, &image.rgba[y * stride]);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  const GLenum error = gl_.GetError();
  NUDGE_DEMAND(error == GL_NO_ERROR, "renderer: GL error " + std::to_string(error));

  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  for (std::size_t i = 0; i < buffers.size(); ++i)
    if (temporary[i]) FreeBuffer(buffers[i]);
  Evict();
  return image;
}

}  // namespace nudge::render

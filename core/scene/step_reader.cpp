// CAD assemblies through OpenCASCADE's XDE (see core/scene/step_reader.h for the contract).
//
// OCCT itself runs in a module of its own (core/scene/occt/occt_reading.cpp, opened by
// core/scene/occt_module.h), which returns the product tree as plain data: names,
// colours, instance placements in millimetres, every product's face triangulations. Here
// the factor mm -> scene unit is applied, once, to every coordinate and placement; the
// nodes that neighbouring faces share are merged (MeshCleaner merges by exact equality,
// and OCCT writes the same 3D point for an edge node into both faces' triangulations), so
// the triangles of a solid close up; instances are named.
//
// Isolation: the whole read runs in a child process; the answer crosses the pipe as the
// byte strings below (same process image on both sides, not a file format).

#include "core/scene/step_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <system_error>
#include <tuple>
#include <utility>

#include "core/scene/mesh_cleanup.h"
#include "core/scene/mesh_serialisation.h"
#include "core/scene/occt_module.h"
#include "core/util/input_error.h"
#include "core/util/isolated_call.h"

namespace nudge {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& message) {
  throw InputError(file.string(), std::nullopt, "", message);
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool IsIges(const std::filesystem::path& file) {
  const std::string ext = Lower(file.extension().string());
  return ext == ".igs" || ext == ".iges";
}

/// The first bytes of the file must look like the format its name claims: OCCT's STEP
/// parser reads some other text without a word and returns an empty model.
void CheckHeader(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(256, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) Fail(file, "the CAD file is empty");
  if (IsIges(file)) return;  // IGES has no magic; its reader checks the 80-column records
  std::size_t start = head.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || head.compare(start, 13, "ISO-10303-21;") != 0)
    Fail(file, "not a STEP file: a STEP file (ISO 10303-21) begins with \"ISO-10303-21;\"");
}

/// Product names, numbered "-1", "-2", ... where a product is placed more than once, made
/// unique against every other name.
void NameInstances(StepAssembly& a) {
  std::map<std::size_t, std::size_t> placed, seen;
  for (const StepInstance& instance : a.instances) ++placed[instance.product];
  std::map<std::string, int> used;
  for (StepInstance& instance : a.instances) {
    const std::string& base = a.products[instance.product].name;
    std::string name = base;
    if (placed[instance.product] > 1) name += "-" + std::to_string(++seen[instance.product]);
    // Two products of one name (or a name like "screw-1" given outright): number again.
    for (int k = 2; used.count(name); ++k) name = base + "-" + std::to_string(k);
    ++used[name];
    instance.name = name;
  }
}

/// A product's mesh from its face triangulations: scaled to the scene, shared nodes merged.
LoadedMesh ProductMesh(const std::filesystem::path& file, const OcctProduct& product, double to_scene) {
  LoadedMesh out;
  MeshLoadStats& stats = out.stats;
  MeshCleaner cleaner(file, 3 * product.triangles.size());
  std::vector<std::uint32_t> index;
  index.reserve(product.nodes_mm.size());
  for (const std::array<double, 3>& p : product.nodes_mm)
    index.push_back(cleaner.AddVertex(Eigen::Vector3d(p[0], p[1], p[2]) * to_scene));
  for (const std::array<std::uint32_t, 3>& t : product.triangles) {
    ++stats.faces_in_file;
    ++stats.triangles_read;
    cleaner.AddTriangle({index[t[0]], index[t[1]], index[t[2]]}, stats);
  }
  stats.triangles_kept = cleaner.TriangleCount();
  if (stats.triangles_kept == 0) Fail(file, "the product \"" + product.name + "\" tessellates to no triangle");
  out.mesh = std::move(cleaner).Finish();
  return out;
}

StepAssembly ReadHere(const std::filesystem::path& file, Units units,
                      const StepTessellation& tessellation) {
  CheckHeader(file);
  OcctReadRequest request;
  request.file = file.string();
  request.iges = IsIges(file);
  request.to_scene = 1e-3 / MetresPerUnit(units).value_or(1e-3);
  request.linear = tessellation.linear;
  request.linear_fraction = StepTessellation::kDefaultLinearFraction;
  request.angular_deg = tessellation.angular_deg.value_or(StepTessellation::kDefaultAngularDeg);
  const OcctReadResult read = ReadWithOcct(request);
  if (!read.error.empty()) Fail(file, read.error);

  StepAssembly out;
  out.file_length_unit = read.file_length_unit;
  for (const OcctProduct& p : read.products) {
    StepProduct& product = out.products.emplace_back();
    product.name = p.name;
    product.linear = p.linear;
    product.angular_deg = p.angular_deg;
    product.solids = p.solids;
    product.colour = p.colour;
    product.mesh = ProductMesh(file, p, request.to_scene);
  }
  for (const OcctInstance& i : read.instances) {
    StepInstance& instance = out.instances.emplace_back();
    instance.product = i.product;
    const auto& [w, x, y, z] = i.rotation_wxyz;
    instance.placement.rotation = Eigen::Quaterniond(w, x, y, z).normalized();
    const auto& [tx, ty, tz] = i.translation_mm;
    instance.placement.position = Eigen::Vector3d(tx, ty, tz) * request.to_scene;
    instance.colour = i.colour ? i.colour : out.products[i.product].colour;
  }
  NameInstances(out);
  return out;
}

// --- The bytes across the pipe. -------------------------------------------------------

void PutSize(std::string& out, std::uint64_t n) { out.append(reinterpret_cast<const char*>(&n), sizeof n); }
void PutDouble(std::string& out, double x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); }
void PutString(std::string& out, const std::string& s) {
  PutSize(out, s.size());
  out += s;
}

class Bytes {
 public:
  explicit Bytes(const std::string& in) : in_(in) {}
  std::uint64_t Size() {
    std::uint64_t n = 0;
    Raw(&n, sizeof n);
    return n;
  }
  double Double() {
    double x = 0;
    Raw(&x, sizeof x);
    return x;
  }
  std::string String() {
    const std::uint64_t n = Size();
    if (in_.size() - at_ < n) throw std::runtime_error("step reader: truncated answer");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool Done() const { return at_ == in_.size(); }

 private:
  void Raw(void* data, std::size_t bytes) {
    if (in_.size() - at_ < bytes) throw std::runtime_error("step reader: truncated answer");
    std::memcpy(data, in_.data() + at_, bytes);
    at_ += bytes;
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

std::string Serialise(const StepAssembly& a) {
  std::string out;
  PutString(out, a.file_length_unit);
  PutSize(out, a.products.size());
  for (const StepProduct& p : a.products) {
    PutString(out, p.name);
    PutString(out, SerialiseMesh(p.mesh));
    PutDouble(out, p.linear);
    PutDouble(out, p.angular_deg);
    PutSize(out, p.solids);
    PutSize(out, p.colour ? 1 : 0);
    for (double c : p.colour.value_or(std::array<double, 3>{})) PutDouble(out, c);
  }
  PutSize(out, a.instances.size());
  for (const StepInstance& i : a.instances) {
    PutString(out, i.name);
    PutSize(out, i.product);
    const Pose& x = i.placement;
    for (double v : {x.position.x(), x.position.y(), x.position.z(), x.rotation.w(), x.rotation.x(),
                     x.rotation.y(), x.rotation.z()})
      PutDouble(out, v);
    PutSize(out, i.colour ? 1 : 0);
    for (double c : i.colour.value_or(std::array<double, 3>{})) PutDouble(out, c);
  }
  return out;
}

StepAssembly Deserialise(const std::string& bytes) {
  Bytes in(bytes);
  StepAssembly a;
  a.file_length_unit = in.String();
  a.products.resize(in.Size());
  for (StepProduct& p : a.products) {
    p.name = in.String();
    p.mesh = DeserialiseMesh(in.String());
    p.linear = in.Double();
    p.angular_deg = in.Double();
    p.solids = in.Size();
    const bool has_colour = in.Size() != 0;
    std::array<double, 3> c{};
    for (double& v : c) v = in.Double();
    if (has_colour) p.colour = c;
  }
  a.instances.resize(in.Size());
  for (StepInstance& i : a.instances) {
    i.name = in.String();
    i.product = in.Size();
    double v[7];
    for (double& x : v) x = in.Double();
    i.placement.position = Eigen::Vector3d(v[0], v[1], v[2]);
    i.placement.rotation = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    const bool has_colour = in.Size() != 0;
    std::array<double, 3> c{};
    for (double& x : c) x = in.Double();
    if (has_colour) i.colour = c;
  }
  if (!in.Done()) throw std::runtime_error("step reader: answer longer than expected");
  return a;
}

/// Generous, as for assimp: only a stuck reader hits it (OCCT tessellates as it reads). A
/// finer angle than the default makes about (default / angle)^2 as many triangles on curved
/// faces, and the tessellation takes as much longer: the limit grows with it.
double ReadTimeLimit(const std::filesystem::path& file, const StepTessellation& tessellation) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  const double finer = tessellation.angular_deg ? StepTessellation::kDefaultAngularDeg / *tessellation.angular_deg : 1.0;
  return (60.0 + 4.0 * (ec ? 0.0 : static_cast<double>(bytes) / 1e6)) * std::max(1.0, finer * finer);
}

void CheckReadable(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) Fail(file, "cannot read CAD file: no such file");
  if (!std::filesystem::is_regular_file(status)) Fail(file, "cannot read CAD file: not a regular file");
}

}  // namespace

bool IsCadFile(const std::filesystem::path& file) {
  const std::string ext = Lower(file.extension().string());
  return ext == ".step" || ext == ".stp" || IsIges(file);
}

const StepAssembly& ReadStepAssembly(const std::filesystem::path& file, Units units,
                                     const StepTessellation& tessellation) {
  CheckReadable(file);
  if (tessellation.linear && !(*tessellation.linear > 0.0))
    Fail(file, "the linear tessellation tolerance must be positive");
  if (tessellation.angular_deg && !(*tessellation.angular_deg > 0.0 && *tessellation.angular_deg < 180.0))
    Fail(file, "the angular tessellation tolerance must be between 0 and 180 degrees");
  // One read per file, units and tessellation in a process: a scene's parts name one file.
  using Key = std::tuple<std::string, std::uintmax_t, std::filesystem::file_time_type, int,
                         std::optional<double>, std::optional<double>>;
  static std::map<Key, StepAssembly> cache;
  std::error_code ec;
  const Key key{std::filesystem::weakly_canonical(file, ec).string(), std::filesystem::file_size(file, ec),
                std::filesystem::last_write_time(file, ec), static_cast<int>(units), tessellation.linear,
                tessellation.angular_deg};
  if (const auto it = cache.find(key); it != cache.end()) return it->second;

  StepAssembly read;
  if (!ParserIsolationEnabled()) {
    read = ReadHere(file, units, tessellation);
  } else {
    const IsolatedOutcome outcome =
        RunIsolated([&] { return Serialise(ReadHere(file, units, tessellation)); }, ReadTimeLimit(file, tessellation));
    if (outcome.status != IsolatedOutcome::Status::kFinished) {
      const char* what = outcome.status == IsolatedOutcome::Status::kCrashed ? "crashed reading"
                                                                             : "did not finish reading";
      Fail(file, std::string("OCCT ") + what + " this CAD file (" + DescribeFailure(outcome) +
                     "): the file is damaged, or uses a part of the format OCCT cannot read");
    }
    read = Deserialise(outcome.result);
  }
  return cache.emplace(key, std::move(read)).first->second;
}

StepMesh LoadStepMesh(const std::filesystem::path& file, const std::optional<std::string>& product,
                      Units units, const StepTessellation& tessellation) {
  const StepAssembly& assembly = ReadStepAssembly(file, units, tessellation);
  StepMesh out;
  out.source.file = file;
  out.source.product = product;
  out.source.file_length_unit = assembly.file_length_unit;
  if (product) {
    std::vector<std::size_t> matches;
    for (std::size_t p = 0; p < assembly.products.size(); ++p)
      if (assembly.products[p].name == *product) matches.push_back(p);
    if (matches.empty())
      for (const StepInstance& instance : assembly.instances)
        if (instance.name == *product) matches.push_back(instance.product);
    if (matches.size() > 1)
      Fail(file, std::to_string(matches.size()) + " products are named \"" + *product +
                     "\": the selector must name one");
    if (matches.empty()) {
      std::string names;
      for (const StepProduct& p : assembly.products) names += (names.empty() ? "" : ", ") + p.name;
      Fail(file, "no product or instance is named \"" + *product + "\" (products: " + names + ")");
    }
    const StepProduct& selected = assembly.products[matches.front()];
    out.loaded = selected.mesh;
    out.source.linear = selected.linear;
    out.source.angular_deg = selected.angular_deg;
    return out;
  }
  for (const StepInstance& instance : assembly.instances) {
    const StepProduct& placed_product = assembly.products[instance.product];
    LoadedMesh placed = placed_product.mesh;
    for (Eigen::Vector3d& v : placed.mesh.vertices) v = instance.placement * v;
    out.loaded.mesh.Append(placed.mesh);
    out.loaded.stats += placed.stats;
    out.source.linear = std::max(out.source.linear, placed_product.linear);
    out.source.angular_deg = placed_product.angular_deg;
  }
  return out;
}

}  // namespace nudge

#include "tools/bench/benchmark_assembly_step.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace nudge::bench {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

step::Primitive StepSolid(const PrimitiveShape& s) {
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
  switch (s.solid) {
    case Solid::kSphere: return step::Sphere{origin, s.size.x()};
    case Solid::kCylinder: return step::Cylinder{origin, up, s.size.x(), s.size.y()};
    case Solid::kTorus: return step::Torus{origin, up, s.size.x(), s.size.y()};
    case Solid::kBox: return step::Box{origin, s.size};
  }
  return step::Box{origin, s.size};
}

/// Every part of the layout, the robot first.
std::vector<const AssemblyPart*> AllParts(const AssemblyLayout& layout) {
  std::vector<const AssemblyPart*> all{&layout.robot};
  for (const AssemblyPart& p : layout.parts) all.push_back(&p);
  return all;
}

/// The instance names `nudge import` gives: a product's name, numbered from 1 when placed
/// more than once.
std::vector<std::string> InstanceNames(const step::AssemblySpec& spec) {
  std::vector<std::size_t> placed(spec.products.size(), 0), seen(spec.products.size(), 0);
  for (const step::InstanceSpec& i : spec.instances) ++placed[i.product];
  std::vector<std::string> names;
  for (const step::InstanceSpec& i : spec.instances) {
    const std::string& name = spec.products[i.product].name;
    names.push_back(placed[i.product] > 1 ? name + "-" + std::to_string(++seen[i.product]) : name);
  }
  return names;
}

/// Runs `nudge ARGS...` (the binary beside this one, as the build puts them); its exit code,
/// -1 when it did not run (127: not found).
int RunNudge(const std::vector<std::string>& args) {
  const std::string binary = (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "nudge").string();
  std::vector<std::string> argv_text{binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

/// The imported scene with each mesh's tessellation set and the active parts' plays.
std::string Adjusted(const std::string& yaml, const std::map<std::string, double>& plays, double angular_deg) {
  std::istringstream in(yaml);
  std::ostringstream out;
  std::ostringstream tessellation;
  tessellation.precision(17);
  tessellation << ", tessellation: {angular_deg: " << angular_deg << "}}";
  std::string line, part;
  while (std::getline(in, line)) {
    const std::string name_key = "  - name: \"";
    if (line.rfind(name_key, 0) == 0) part = line.substr(name_key.size(), line.size() - name_key.size() - 1);
    if (line.find("mesh: {file: ") != std::string::npos && line.back() == '}')
      line = line.substr(0, line.size() - 1) + tessellation.str();
    const auto play = plays.find(part);
    if (line.rfind("    play: ", 0) == 0 && play != plays.end()) {
      std::ostringstream p;
      p.precision(17);
      p << "    play: " << play->second;
      line = p.str();
    }
    out << line << "\n";
  }
  return out.str();
}

}  // namespace

step::AssemblySpec LayoutStepAssembly(const AssemblyLayout& layout) {
  step::AssemblySpec spec;
  spec.name = "benchmark-gearbox";
  std::map<std::string, std::size_t> stems;  // mesh stem -> parts with it
  for (const AssemblyPart* p : AllParts(layout)) ++stems[p->mesh];
  std::map<std::string, std::size_t> product_of;  // product name -> index
  for (const AssemblyPart* p : AllParts(layout)) {
    const std::string name = stems[p->mesh] > 1 ? p->mesh : p->name;
    auto it = product_of.find(name);
    if (it == product_of.end()) {
      it = product_of.emplace(name, spec.products.size()).first;
      spec.products.push_back({name, {StepSolid(p->shape)}, {}, std::nullopt});
    }
    spec.instances.push_back({it->second, p->pose});
  }
  return spec;
}

WrittenStepAssembly WriteAssemblyStep(const AssemblyLayout& layout, const std::filesystem::path& dir,
                                      double angular_deg) {
  std::filesystem::create_directories(dir);
  WrittenStepAssembly out;
  out.step = dir / "assembly.step";
  out.scene = dir / "scene.yaml";
  const step::AssemblySpec spec = LayoutStepAssembly(layout);
  auto t = Clock::now();
  step::WriteStepAssembly(spec, out.step);
  out.write_s = Since(t);
  out.parts = layout.parts.size();
  out.products = spec.products.size();

  const std::vector<std::string> names = InstanceNames(spec);
  const std::vector<const AssemblyPart*> all = AllParts(layout);
  std::vector<std::string> args{"import", out.step.string(), "-o", dir.string(), "--force", "--robot", names[0],
                                "--play", "1"};
  std::map<std::string, double> plays;
  for (std::size_t k = 1; k < all.size(); ++k) {
    if (all[k]->play > 0.0) {
      plays[names[k]] = all[k]->play;
      continue;
    }
    args.push_back("--frame");
    args.push_back(names[k]);
  }
  t = Clock::now();
  const int code = RunNudge(args);
  out.import_s = Since(t);
  if (code != 0) throw std::runtime_error("nudge import " + out.step.string() + " exited with " + std::to_string(code));
  std::ifstream in(out.scene);
  std::ostringstream yaml;
  yaml << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read " + out.scene.string());
  std::ofstream(out.scene) << Adjusted(yaml.str(), plays, angular_deg);
  return out;
}

}  // namespace nudge::bench

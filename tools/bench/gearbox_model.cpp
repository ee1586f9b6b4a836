#include "tools/bench/gearbox_model.h"

#include <array>
#include <cmath>
#include <exception>
#include <iostream>
#include <numbers>

#include <Eigen/Geometry>

namespace nudge::bench {
namespace {

using step::Box;
using step::Cylinder;
using V = Eigen::Vector3d;

const V kUp(0, 0, 1);
const V kPlusX(1, 0, 0);

using Rgb = std::array<double, 3>;
const Rgb kHousingGreen{0.30, 0.45, 0.36};  // painted cast iron
const Rgb kSteel{0.78, 0.79, 0.82};
const Rgb kBrass{0.80, 0.62, 0.25};
const Rgb kCoverAluminium{0.76, 0.77, 0.79};
const Rgb kBlackOxide{0.22, 0.22, 0.25};

Pose At(const V& position, const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  Pose pose;
  pose.position = position;
  pose.rotation = rotation;
  return pose;
}

}  // namespace

step::AssemblySpec GearboxAssembly() {
  // Colours as a CAD system would give them (sRGB), one per product; tools/step writes them
  // in a fixed order, so the file is the same each time (GearboxModel tests it).
  step::AssemblySpec a;
  a.name = "gearbox";
  // 0: the housing, a 100 x 100 x 80 block: the pocket [-31, 31]^2 x [40, 80] open at the top,
  // the bearing's bore below it, the shaft's hole below that, the screws' holes.
  step::ProductSpec housing{"housing", {Box{V(-50, -50, 0), V(50, 50, 80)}}, {}, kHousingGreen};
  housing.cut.push_back(Box{V(-31, -31, 40), V(31, 31, 81)});
  housing.cut.push_back(Cylinder{V(0, 0, 20), kUp, 16.0, 21.0});
  housing.cut.push_back(Cylinder{V(0, 0, 4), kUp, 8.0, 17.0});
  housing.cut.push_back(Cylinder{V(30, 0, 75), kPlusX, 3.25, 21.0});  // the locking screw's
  for (double x : {-40.5, 40.5})
    for (double y : {-40.5, 40.5}) housing.cut.push_back(Cylinder{V(x, y, 57), kUp, 3.25, 24.0});
  a.products.push_back(housing);
  // 1: the shaft, standing in the bearing, its top 5 mm below the cover.
  a.products.push_back({"shaft", {Cylinder{V(0, 0, 5), kUp, 7.5, 40.0}}, {}, kSteel});
  // 2: the bearing, a ring in its bore around the shaft.
  a.products.push_back(
      {"bearing", {Cylinder{V(0, 0, 22), kUp, 15.5, 16.0}}, {Cylinder{V(0, 0, 21), kUp, 8.0, 18.0}}, kBrass});
  // 3: the cover, a 60 x 60 x 20 plug, its frame at its centre.
  a.products.push_back({"cover", {Box{V(-30, -30, -10), V(30, 30, 10)}}, {}, kCoverAluminium});
  // 4: the screw: an M6-like shank 22 long along its z from its tip at the origin, a head 4 long.
  a.products.push_back(
      {"screw", {Cylinder{V(0, 0, 0), kUp, 3.0, 22.0}, Cylinder{V(0, 0, 22), kUp, 5.0, 4.0}}, {}, kBlackOxide});

  a.instances.push_back({0, At(V::Zero())});
  a.instances.push_back({1, At(V::Zero())});
  a.instances.push_back({2, At(V::Zero())});
  a.instances.push_back({3, At(V(0, 0, 60))});
  for (double x : {-40.5, 40.5})
    for (double y : {-40.5, 40.5}) a.instances.push_back({4, At(V(x, y, 58))});
  // The locking screw: the screw turned so that its z runs along +x, its tip at x = 28, 3 mm
  // into the pocket (whose wall is at x = 31), at the height z = 75 of the pocket's top part.
  a.instances.push_back(
      {4, At(V(28, 0, 75), Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, V::UnitY())))});
  return a;
}

void GearboxStepCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("gearbox-step", "Write the bundled gearbox STEP assembly (models/gearbox)");
  command_->add_option("file", file_, "The STEP file to write")->required();
  command_->add_option("--unit", unit_, "The file's length unit")
      ->check(CLI::IsMember({"mm", "in", "m"}));
}

int GearboxStepCommand::Run() const {
  const step::StepUnit unit = unit_ == "in"  ? step::StepUnit::kInch
                              : unit_ == "m" ? step::StepUnit::kMetre
                                             : step::StepUnit::kMillimetre;
  try {
    step::WriteStepAssembly(GearboxAssembly(), file_, unit);
  } catch (const std::exception& e) {
    std::cerr << "nudge-bench gearbox-step: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << file_.string() << "\n";
  return 0;
}

}  // namespace nudge::bench

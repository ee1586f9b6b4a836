#include "core/scene/input_ranges.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/scene/scene.h"
#include "core/util/number_format.h"

namespace nudge::ranges {

double SceneSizeOf(const Scene& scene) {
  double size = scene.robot.mesh.RadiusAbout();
  for (const Part& part : scene.parts) size = std::max(size, part.mesh.RadiusAbout());
  return size;
}

// A scene with no geometry yet (S = 0: one built in code, before any mesh) has no size to
// compare a length with: the cap on mesh coordinates keeps its arithmetic finite instead.
double MaxSceneLength(const Scene& scene) {
  const double size = SceneSizeOf(scene);
  return size > 0.0 ? kSceneSizeFactor * size : kMaxMeshCoordinate;
}

std::string SceneLengthLimitText(const Scene& scene) {
  const std::string unit = " " + UnitsName(scene.units);
  std::string text = "at most ";
  if (!(SceneSizeOf(scene) > 0.0))
    return text + FormatRounded(kMaxMeshCoordinate) + unit + " in magnitude (the scene has no mesh to size it by)";
  text += FormatRounded(MaxSceneLength(scene)) + unit + " in magnitude (";
  text += FormatRounded(kSceneSizeFactor) + " times the scene's size, " + FormatRounded(SceneSizeOf(scene)) + unit;
  text += ": the largest distance of a mesh vertex from its body's origin)";
  return text;
}

bool Underflows(std::string_view text, double value) {
  if (value != 0.0 && std::abs(value) >= std::numeric_limits<double>::min()) return false;
  if (!std::isfinite(value)) return false;
  const std::string_view mantissa = text.substr(0, text.find_first_of("eEpP"));
  return mantissa.find_first_of("123456789") != std::string_view::npos;
}

std::string UnderflowText() {
  // std::numeric_limits<double>::min(), the smallest normal double.
  return "0 or at least 2.2e-308 in magnitude (a smaller non-zero number underflows)";
}

NumberText ParseNumberText(std::string_view text, double& value) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, std::chars_format::general);
  if (end != text.data() + text.size()) return NumberText::kNotANumber;
  if (ec == std::errc::result_out_of_range) {
    // Overflow or underflow: strtod tells them apart (underflow gives a tiny or zero value).
    v = std::strtod(std::string(text).c_str(), nullptr);
  } else if (ec != std::errc()) {
    return NumberText::kNotANumber;
  }
  if (!std::isfinite(v)) return NumberText::kNotFinite;
  value = v;
  return Underflows(text, v) ? NumberText::kUnderflow : NumberText::kNumber;
}

std::optional<CoordinateBeyondLimit> FindCoordinateBeyondLimit(const std::vector<Eigen::Vector3d>& vertices,
                                                               const Eigen::Vector3d& scale) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const double largest = vertices[i].cwiseProduct(scale).cwiseAbs().maxCoeff();
    if (!(largest <= kMaxMeshCoordinate)) return CoordinateBeyondLimit{i, largest};
  }
  return std::nullopt;
}

std::string CoordinateBeyondLimitText(const std::string& file, double largest, const std::string& scaled) {
  return file + " has a coordinate of " + FormatRounded(largest) + scaled +
         ": mesh coordinates must be at most " + FormatNumber(kMaxMeshCoordinate) + " in magnitude";
}

std::string FormatRounded(double value) { return FormatSignificant(value, 4); }

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace nudge::ranges

#include "core/input_ranges.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/scene.h"

namespace nudge::ranges {

double SceneSizeOf(const Scene& scene) {
  double size = scene.robot.mesh.RadiusAbout();
  for (const Part& part : scene.parts) size = std::max(size, part.mesh.RadiusAbout());
  return size;
}

double MaxSceneLength(const Scene& scene) { return kSceneSizeFactor * SceneSizeOf(scene); }

std::string SceneLengthLimitText(const Scene& scene) {
  const std::string unit = " " + UnitsName(scene.units);
  std::string text = "at most ";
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

std::string FormatRounded(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace nudge::ranges

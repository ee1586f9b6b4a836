#pragma once
// Length units of a scene. Every length of a scene and of its meshes is in these units;
// nudge never converts, it only reports the unit next to each number.

#include <optional>
#include <string>
#include <string_view>

namespace nudge {

enum class Units {
  kMillimetre,
  kCentimetre,
  kMetre,
  kInch,
  kUnspecified,  ///< OMPL.app .cfg problems carry no unit.
};

/// Parses "mm", "cm", "m" or "in"; nullopt for anything else.
std::optional<Units> ParseUnits(std::string_view text);
/// The scene-format spelling ("mm", ...); "units" for kUnspecified.
std::string UnitsName(Units units);
/// A printed number with its unit: "1.5 mm"; for kUnspecified "1 unit" when the number
/// is "1", else "0.5 units" (never "1 units").
std::string WithUnits(const std::string& number, Units units);
/// Metres per unit; nullopt for kUnspecified.
std::optional<double> MetresPerUnit(Units units);

}  // namespace nudge

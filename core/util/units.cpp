#include "core/util/units.h"

namespace nudge {

std::optional<Units> ParseUnits(std::string_view text) {
  if (text == "mm") return Units::kMillimetre;
  if (text == "cm") return Units::kCentimetre;
  if (text == "m") return Units::kMetre;
  if (text == "in") return Units::kInch;
  return std::nullopt;
}

std::string UnitsName(Units units) {
  switch (units) {
    case Units::kMillimetre: return "mm";
    case Units::kCentimetre: return "cm";
    case Units::kMetre: return "m";
    case Units::kInch: return "in";
    case Units::kUnspecified: return "units";
  }
  return "units";
}

std::optional<double> MetresPerUnit(Units units) {
  switch (units) {
    case Units::kMillimetre: return 1e-3;
    case Units::kCentimetre: return 1e-2;
    case Units::kMetre: return 1.0;
    case Units::kInch: return 0.0254;
    case Units::kUnspecified: return std::nullopt;
  }
  return std::nullopt;
}

std::string WithUnits(const std::string& number, Units units) {
  if (units == Units::kUnspecified) return number + (number == "1" || number == "-1" ? " unit" : " units");
  return number + " " + UnitsName(units);
}

}  // namespace nudge

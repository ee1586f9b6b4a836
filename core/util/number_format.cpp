#include "core/util/number_format.h"

#include <cmath>
#include <cstdio>

namespace nudge {

std::string FormatSignificant(double value, int digits) {
  char buffer[48];  // "%.17g" of -2.2250738585072014e-308 takes 24
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string FormatLength(double value) {
  if (std::abs(value) >= 1000.0) {
    char buffer[48];  // the limits of core/scene/input_ranges.h keep lengths below 2e24
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  return FormatSignificant(value, 3);
}

std::string FormatSeconds(double seconds, int decimals_below_ten) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f s", seconds < 10.0 ? decimals_below_ten : 1, seconds);
  return buffer;
}

}  // namespace nudge

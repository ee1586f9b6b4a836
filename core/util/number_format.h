#pragma once
// Numbers as nudge prints them in messages, tables, reports and pictures: the one place for
// printf's "%g"-style text, so that the same number reads the same everywhere.

#include <string>

namespace nudge {

/// printf's "%.<digits>g" of `value`: `digits` significant digits (1 to 17), trailing zeros
/// dropped, an exponent for very large or small magnitudes. FormatSignificant(v, 6) is "%g".
std::string FormatSignificant(double value, int digits);

/// A length, a play or a scale factor as the reports say it: three significant digits
/// ("1.59", "0.0123"), whole units from 1000 on in magnitude ("1250", not "1.25e+03").
std::string FormatLength(double value);

/// A duration: `decimals_below_ten` decimals below 10 s, one from 10 s on ("0.54 s", "29.2 s").
std::string FormatSeconds(double seconds, int decimals_below_ten);

}  // namespace nudge

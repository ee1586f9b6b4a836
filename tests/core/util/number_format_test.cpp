#include "core/util/number_format.h"

#include <gtest/gtest.h>

#include <limits>

namespace nudge {
namespace {

TEST(FormatSignificant, IsPrintfG) {
  EXPECT_EQ(FormatSignificant(1.590170, 3), "1.59");
  EXPECT_EQ(FormatSignificant(0.000123456, 3), "0.000123");
  EXPECT_EQ(FormatSignificant(1250.4, 3), "1.25e+03");
  EXPECT_EQ(FormatSignificant(2.0, 3), "2");
  EXPECT_EQ(FormatSignificant(1e9, 4), "1e+09");
  EXPECT_EQ(FormatSignificant(1732050807.5, 4), "1.732e+09");
  EXPECT_EQ(FormatSignificant(0.001, 6), "0.001");  // "%g"
  EXPECT_EQ(FormatSignificant(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(FormatSignificant(-std::numeric_limits<double>::min(), 17), "-2.2250738585072014e-308");
}

TEST(FormatLength, WholeUnitsFromAThousand) {
  EXPECT_EQ(FormatLength(999.4), "999");
  EXPECT_EQ(FormatLength(999.6), "1e+03");  // below 1000 before rounding: three digits
  EXPECT_EQ(FormatLength(1000.0), "1000");
  EXPECT_EQ(FormatLength(-2500.5), "-2500");  // %.0f rounds half to even
  EXPECT_EQ(FormatLength(2.5e24), "2500000000000000226492416");
}

TEST(FormatSeconds, DecimalsBelowTenOneAbove) {
  EXPECT_EQ(FormatSeconds(0.544, 2), "0.54 s");
  EXPECT_EQ(FormatSeconds(0.544, 3), "0.544 s");
  EXPECT_EQ(FormatSeconds(9.999, 2), "10.00 s");  // chosen by the value, not its text
  EXPECT_EQ(FormatSeconds(29.217, 2), "29.2 s");
}

}  // namespace
}  // namespace nudge

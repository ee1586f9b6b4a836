#include "core/util/units.h"

#include <gtest/gtest.h>

namespace nudge {
namespace {

TEST(Units, ParsesEverySpellingOfTheFormat) {
  EXPECT_EQ(ParseUnits("mm"), Units::kMillimetre);
  EXPECT_EQ(ParseUnits("cm"), Units::kCentimetre);
  EXPECT_EQ(ParseUnits("m"), Units::kMetre);
  EXPECT_EQ(ParseUnits("in"), Units::kInch);
  EXPECT_FALSE(ParseUnits("MM"));
  EXPECT_FALSE(ParseUnits("inch"));
  EXPECT_FALSE(ParseUnits(""));
}

TEST(Units, NamesRoundTripAndScale) {
  for (Units u : {Units::kMillimetre, Units::kCentimetre, Units::kMetre, Units::kInch})
    EXPECT_EQ(ParseUnits(UnitsName(u)), u);
  EXPECT_DOUBLE_EQ(*MetresPerUnit(Units::kInch), 0.0254);
  EXPECT_DOUBLE_EQ(*MetresPerUnit(Units::kMillimetre), 0.001);
  EXPECT_FALSE(MetresPerUnit(Units::kUnspecified));
}

}  // namespace
}  // namespace nudge

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/core/units.hpp"

namespace fragdem {
namespace {

using namespace dimension;

double si(std::string_view text, Dimension d) {
  const auto p = parse_scalar(text, d);
  EXPECT_TRUE(p.ok()) << text << ": " << p.error();
  return p.ok() ? p.value() : std::nan("");
}

TEST(Units, ScenarioExamplesConvertToSi) {
  EXPECT_DOUBLE_EQ(si("1.36 mm", kLength), 1.36e-3);
  EXPECT_DOUBLE_EQ(si("2.2 GPa", kPressure), 2.2e9);
  EXPECT_DOUBLE_EQ(si("12 MPa", kPressure), 12e6);
  EXPECT_DOUBLE_EQ(si("0.1 m/s", kVelocity), 0.1);
  EXPECT_DOUBLE_EQ(si("2180 kg/m^3", kDensity), 2180);
  EXPECT_DOUBLE_EQ(si("5e-7 mm/s", kVelocity), 5e-10);
  EXPECT_DOUBLE_EQ(si("1e5 N/m", kStiffness), 1e5);
  EXPECT_DOUBLE_EQ(si("80 N/m", kStiffness), 80);
  EXPECT_DOUBLE_EQ(si("30 deg", kAngle), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(si("15 %", kDimensionless), 0.15);
  EXPECT_DOUBLE_EQ(si("1e-8 s", kTime), 1e-8);
  EXPECT_DOUBLE_EQ(si("9.81 m/s^2", kAcceleration), 9.81);
  EXPECT_DOUBLE_EQ(si("0.5 N*m", kEnergy), 0.5);
  EXPECT_DOUBLE_EQ(si("1e3 N/m^2", kPressure), 1e3);
}

// The units of a laboratory's test sheet: loading rates, durations, stresses, forces, ratios.
TEST(Units, LaboratoryUnitsPeopleType) {
  EXPECT_DOUBLE_EQ(si("0.5 mm/min", kVelocity), 0.5e-3 / 60);  // a UCS platen rate
  EXPECT_DOUBLE_EQ(si("2 mm/s", kVelocity), 2e-3);
  EXPECT_DOUBLE_EQ(si("10 min", kTime), 600);
  EXPECT_DOUBLE_EQ(si("1.5 h", kTime), 5400);
  EXPECT_DOUBLE_EQ(si("3 ms", kTime), 3e-3);  // milli-second, not a minute prefix
  EXPECT_NEAR(si("1000 psi", kPressure), 6.894757e6, 1);
  EXPECT_DOUBLE_EQ(si("250 kPa", kPressure), 2.5e5);
  EXPECT_DOUBLE_EQ(si("36.8 GPa", kPressure), 36.8e9);
  EXPECT_DOUBLE_EQ(si("12 kN", kForce), 1.2e4);
  EXPECT_DOUBLE_EQ(si("30 %", kDimensionless), 0.3);
  EXPECT_DOUBLE_EQ(si("1 kN/min", kForce.times(kTime.power(-1))), 1e3 / 60);
  EXPECT_FALSE(parse_scalar("3 kmin", kTime).ok());  // no prefixes on min, h, psi
}

TEST(Units, PrefixesOnEveryBaseUnit) {
  EXPECT_DOUBLE_EQ(si("3 nm", kLength), 3e-9);
  EXPECT_DOUBLE_EQ(si("3 um", kLength), 3e-6);
  EXPECT_DOUBLE_EQ(si("3 \xC2\xB5m", kLength), 3e-6);  // micro sign
  EXPECT_DOUBLE_EQ(si("3 \xCE\xBCs", kTime), 3e-6);    // Greek mu
  EXPECT_DOUBLE_EQ(si("3 cm", kLength), 0.03);
  EXPECT_DOUBLE_EQ(si("3 km", kLength), 3e3);
  EXPECT_DOUBLE_EQ(si("3 mg", kMass), 3e-6);
  EXPECT_DOUBLE_EQ(si("3 kg", kMass), 3);
  EXPECT_DOUBLE_EQ(si("3 ms", kTime), 3e-3);
  EXPECT_DOUBLE_EQ(si("3 kN", kForce), 3e3);
  EXPECT_DOUBLE_EQ(si("3 kJ", kEnergy), 3e3);
  EXPECT_DOUBLE_EQ(si("3 MW", kPower), 3e6);
  EXPECT_DOUBLE_EQ(si("3 mrad", kAngle), 3e-3);
  EXPECT_DOUBLE_EQ(si("3 g/cm^3", kDensity), 3000);
}

TEST(Units, CompoundExpressions) {
  EXPECT_DOUBLE_EQ(si("2 m/(s*N)", kServoGain), 2);
  EXPECT_DOUBLE_EQ(si("2 m/s/N", kServoGain), 2);
  EXPECT_DOUBLE_EQ(si("2 N m", kEnergy), 2);  // juxtaposition multiplies
  EXPECT_DOUBLE_EQ(si("2 kg m^-1 s^-2", kPressure), 2);
  EXPECT_DOUBLE_EQ(si("4 1/s", kFrequency), 4);
  EXPECT_DOUBLE_EQ(si("4 Hz", kFrequency), 4);
  EXPECT_DOUBLE_EQ(si("1.5mm", kLength), 1.5e-3);  // no space
  EXPECT_DOUBLE_EQ(si("+2 mm", kLength), 2e-3);
  EXPECT_DOUBLE_EQ(si("0.3", kDimensionless), 0.3);
}

TEST(Units, RadianIsOptionalWhereAnAngleIsExpected) {
  EXPECT_DOUBLE_EQ(si("10 rad/s", kAngularVelocity), 10);
  EXPECT_DOUBLE_EQ(si("10 1/s", kAngularVelocity), 10);
  EXPECT_DOUBLE_EQ(si("180 deg/s", kAngularVelocity), std::numbers::pi);
  // ... but an angle is not a plain number: "30 deg" is no friction coefficient.
  const auto p = parse_scalar("30 deg", kDimensionless);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("got an angle \"30 deg\""), std::string::npos) << p.error();
}

TEST(Units, DimensionOfAUnit) {
  const auto q = parse_unit("kg/m^3");
  ASSERT_TRUE(q.ok()) << q.error();
  EXPECT_EQ(q.value().dimension, kDensity);
  EXPECT_DOUBLE_EQ(q.value().value, 1.0);
  const auto e = parse_unit("N*m");
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e.value().dimension, kEnergy);
  EXPECT_EQ(parse_unit("").value().dimension, kDimensionless);
  EXPECT_EQ(parse_unit("%").value().value, 0.01);
}

TEST(Units, IncompatibleUnitNamesWhatWasExpected) {
  const auto p = parse_scalar("3 MPa", kLength);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error(), "expected a length (e.g. \"1.36 mm\"), got a pressure \"3 MPa\"");
}

TEST(Units, BareNumberStringForADimensionedQuantityIsExplained) {
  const auto p = parse_scalar("0.01", kLength);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("got a dimensionless number \"0.01\""), std::string::npos) << p.error();
  EXPECT_NE(p.error().find("write it without quotes"), std::string::npos) << p.error();
}

TEST(Units, UnknownAndMalformedUnitsAreErrors) {
  for (const char* bad : {"3 furlong", "3 mmm", "3 m^", "3 m^x", "3 (m", "3 m/", "3 kdeg", "3 m^99",
                          "3 m)", "3 m**s", "3 k%"}) {
    const auto p = parse_scalar(bad, kLength);
    EXPECT_FALSE(p.ok()) << bad;
    EXPECT_NE(p.error().find("bad unit"), std::string::npos) << bad << ": " << p.error();
    EXPECT_NE(p.error().find("expected a length"), std::string::npos) << bad << ": " << p.error();
  }
  EXPECT_NE(parse_scalar("3 furlong", kLength).error().find("unknown unit `furlong`"),
            std::string::npos);
}

TEST(Units, NumbersMustBeFinite) {
  for (const char* bad : {"mm", "", "inf m", "nan m", "1e999 m", "abc"}) {
    EXPECT_FALSE(parse_scalar(bad, kLength).ok()) << bad;
  }
  EXPECT_FALSE(
      parse_scalar("1e300 Gm^12", kLength).ok());     // also a wrong dimension; must not crash
  EXPECT_FALSE(parse_quantity("1e300 GPa^12").ok());  // overflows to inf
}

TEST(Units, DeepParenthesesAreRefusedNotRecursedInto) {
  const std::string deep = "1 " + std::string(10000, '(') + "m" + std::string(10000, ')');
  const auto p = parse_quantity(deep);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("nested too deeply"), std::string::npos);
  EXPECT_TRUE(parse_scalar("1 ((m))", kLength).ok());
}

TEST(Units, VectorsTakeThreeNumbersAndOneUnit) {
  const auto v = parse_vector("0 0 -0.1 m/s", kVelocity);
  ASSERT_TRUE(v.ok()) << v.error();
  EXPECT_DOUBLE_EQ(v.value().z(), -0.1);
  EXPECT_DOUBLE_EQ(v.value().x(), 0.0);
  const auto mm = parse_vector("1, 2, 3 mm", kLength);
  ASSERT_TRUE(mm.ok()) << mm.error();
  EXPECT_DOUBLE_EQ(mm.value().y(), 2e-3);
  const auto g = parse_vector("0 0 -9.81 m/s^2", kAcceleration);
  ASSERT_TRUE(g.ok());
  EXPECT_DOUBLE_EQ(g.value().z(), -9.81);
  const auto direction = parse_vector("0 0 1", kDimensionless);
  ASSERT_TRUE(direction.ok());
  EXPECT_DOUBLE_EQ(direction.value().z(), 1.0);
}

TEST(Units, BadVectorsSayWhatIsExpected) {
  const auto two = parse_vector("0 -0.1 m/s", kVelocity);
  ASSERT_FALSE(two.ok());
  EXPECT_NE(two.error().find("three numbers and one unit"), std::string::npos) << two.error();
  const auto wrong = parse_vector("0 0 1 MPa", kVelocity);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("got a pressure"), std::string::npos) << wrong.error();
  EXPECT_NE(wrong.error().find("\"0 0 0.1 m/s\""), std::string::npos) << wrong.error();
}

TEST(Units, DescriptionsOfDimensions) {
  EXPECT_EQ(describe(kPressure), "a pressure");
  EXPECT_EQ(si_unit(kDensity), "kg/m^3");
  EXPECT_EQ(expectation(kLength), "a length (e.g. \"1.36 mm\")");
  EXPECT_EQ(describe(Dimension{1, 1, -3, 0}), "a quantity in kg m s^-3");
  EXPECT_TRUE(is_compatible(kAngularVelocity, kFrequency));
  EXPECT_FALSE(is_compatible(kFrequency, kAngularVelocity));
  EXPECT_FALSE(is_compatible(kLength, kArea));
}

}  // namespace
}  // namespace fragdem

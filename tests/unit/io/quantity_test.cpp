#include "simspace/io/quantity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"

namespace simspace::io {
namespace {

constexpr double k_eps = std::numeric_limits<double>::epsilon();
/// A unit factor is an exact decimal rounded once to double, then multiplied by at most a few
/// other such factors (slug*ft^2 takes three products): four roundings of eps/2 each.
constexpr double k_rel_factor = 4.0 * k_eps;
/// The brief quotes the slug truncated to nine decimals (14.593902937 kg; the exact value is
/// 14.593902937206...), so it can be short by up to one unit of the ninth decimal.
constexpr double k_abs_slug_digits_kg = 1.0e-9;
constexpr double k_pi = 3.14159265358979323846;

/// The SI value of "1 <unit>", and its dimension, from NIST SP 811 (2008) appendix B or the
/// SI brochure, written out independently of the parser's table.
struct UnitCase {
  std::string unit;
  double expected_si;
  Dimension dim;
};

class EveryUnit : public ::testing::TestWithParam<UnitCase> {};

TEST_P(EveryUnit, OneUnitIsItsExactSiValue) {
  const UnitCase& c = GetParam();
  const Quantity q = parse_quantity("1 " + c.unit);
  EXPECT_TRUE(q.has_unit);
  EXPECT_EQ(q.dim, c.dim) << c.unit << " has dimension " << si_unit(q.dim);
  EXPECT_NEAR(q.value_si, c.expected_si, k_rel_factor * c.expected_si) << c.unit;
}

INSTANTIATE_TEST_SUITE_P(
    Units, EveryUnit,
    ::testing::Values(
        UnitCase{"m", 1.0, Dim::length}, UnitCase{"km", 1000.0, Dim::length},
        UnitCase{"cm", 0.01, Dim::length}, UnitCase{"mm", 0.001, Dim::length},
        UnitCase{"ft", 0.3048, Dim::length}, UnitCase{"in", 0.0254, Dim::length},
        UnitCase{"mi", 1609.344, Dim::length}, UnitCase{"nmi", 1852.0, Dim::length},
        UnitCase{"s", 1.0, Dim::time}, UnitCase{"ms", 0.001, Dim::time},
        UnitCase{"min", 60.0, Dim::time}, UnitCase{"h", 3600.0, Dim::time},
        UnitCase{"kg", 1.0, Dim::mass}, UnitCase{"g", 0.001, Dim::mass},
        UnitCase{"t", 1000.0, Dim::mass}, UnitCase{"lb", 0.45359237, Dim::mass},
        UnitCase{"lbm", 0.45359237, Dim::mass},
        UnitCase{"slug", 14.59390293720636482939632545931758530184, Dim::mass},
        UnitCase{"N", 1.0, Dim::force}, UnitCase{"kN", 1.0e3, Dim::force},
        UnitCase{"MN", 1.0e6, Dim::force}, UnitCase{"lbf", 4.4482216152605, Dim::force},
        UnitCase{"Pa", 1.0, Dim::pressure}, UnitCase{"kPa", 1.0e3, Dim::pressure},
        UnitCase{"MPa", 1.0e6, Dim::pressure}, UnitCase{"bar", 1.0e5, Dim::pressure},
        UnitCase{"mbar", 100.0, Dim::pressure}, UnitCase{"atm", 101325.0, Dim::pressure},
        UnitCase{"psf", 47.88025898033584261612967670379785204015, Dim::pressure},
        UnitCase{"psi", 6894.757293168361336722673445346890693781, Dim::pressure},
        UnitCase{"rad", 1.0, Dim::angle}, UnitCase{"deg", k_pi / 180.0, Dim::angle},
        UnitCase{"rev", 2.0 * k_pi, Dim::angle}, UnitCase{"K", 1.0, Dim::temperature},
        UnitCase{"degR", 5.0 / 9.0, Dim::temperature}, UnitCase{"Hz", 1.0, Dim::frequency},
        UnitCase{"J", 1.0, Dim::energy}, UnitCase{"W", 1.0, Dim::power}),
    [](const ::testing::TestParamInfo<UnitCase>& p) { return p.param.unit; });

TEST(Quantity, ExactFactorsFromTheBrief) {
  EXPECT_EQ(parse_quantity("1 ft").value_si, 0.3048);
  EXPECT_EQ(parse_quantity("1 deg").value_si, k_pi / 180.0);
  EXPECT_NEAR(parse_quantity("1 lbf").value_si, 4.4482216152605, k_rel_factor * 4.45);
  EXPECT_NEAR(parse_quantity("1 slug").value_si, 14.593902937, k_abs_slug_digits_kg);
}

/// Strings from the brief, with their SI values worked out by hand.
struct ExampleCase {
  std::string text;
  double expected_si;
  Dimension dim;
};

class BriefExample : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(BriefExample, ParsesToSi) {
  const ExampleCase& c = GetParam();
  EXPECT_NEAR(parse_quantity(c.text, c.dim), c.expected_si, k_rel_factor * std::abs(c.expected_si))
      << c.text;
}

INSTANTIATE_TEST_SUITE_P(
    Examples, BriefExample,
    ::testing::Values(
        ExampleCase{"30000 ft", 9144.0, Dim::length},
        ExampleCase{"55.22 deg", 55.22 * k_pi / 180.0, Dim::angle},
        ExampleCase{"1000 ft/s", 304.8, Dim::speed},
        ExampleCase{"2 rev/s", 4.0 * k_pi, Dim::angular_rate},
        ExampleCase{"10 deg/s", 10.0 * k_pi / 180.0, Dim::angular_rate},
        ExampleCase{"1.225 kg/m^3", 1.225, Dim::density},
        ExampleCase{"0.0023769 slug/ft^3", 0.0023769 * 515.3788183931962, Dim::density},
        ExampleCase{"9.81 m/s^2", 9.81, Dim::acceleration},
        ExampleCase{"10 km", 10000.0, Dim::length}, ExampleCase{"1.5e3 N", 1500.0, Dim::force},
        ExampleCase{"3600 s", 3600.0, Dim::time}, ExampleCase{"1 min", 60.0, Dim::time},
        ExampleCase{"300 K", 300.0, Dim::temperature},
        ExampleCase{"518.67 degR", 288.15, Dim::temperature},
        ExampleCase{"101.325 kPa", 101325.0, Dim::pressure},
        ExampleCase{"0.1 slug*ft^2", 0.13558179483314004, Dim::inertia},
        ExampleCase{"200 lbf", 889.6443230521, Dim::force},
        ExampleCase{"1 atm", 101325.0, Dim::pressure},
        ExampleCase{"7.5 psf", 7.5 * 47.880258980335843, Dim::pressure},
        ExampleCase{"280 s", 280.0, Dim::time}, ExampleCase{"250 kg/s", 250.0, Dim::mass_flow},
        ExampleCase{"2 m^-1*m^2", 2.0, Dim::length},
        ExampleCase{"1 kg/m/s", 1.0, Dim::mass / Dim::length / Dim::time},
        ExampleCase{"1 N * m", 1.0, Dim::moment}, ExampleCase{"10km", 10000.0, Dim::length},
        ExampleCase{"  +2.5  m ", 2.5, Dim::length},
        ExampleCase{"-3 deg", -3.0 * k_pi / 180.0, Dim::angle}));

TEST(Quantity, PlainNumbersAreSiExceptForAngles) {
  const Quantity q = parse_quantity("0.5");
  EXPECT_FALSE(q.has_unit);
  EXPECT_EQ(q.dim, Dim::dimensionless);
  EXPECT_EQ(parse_quantity("-1.5e3", Dim::force), -1500.0);
  EXPECT_EQ(parse_quantity("2", Dim::frequency), 2.0);
  EXPECT_EQ(parse_quantity("3", Dim::dimensionless / Dim::angle), 3.0);  // per rad
  // 90 could be degrees or radians: an angle, an angular rate or acceleration needs a unit.
  const SourceLocation where{"m.yaml", 7, "initial.attitude.pitch"};
  try {
    parse_quantity("90", Dim::angle, where);
    ADD_FAILURE() << "a plain angle was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "m.yaml:7: initial.attitude.pitch: an angle needs a unit (deg or rad), got the "
                 "plain number '90'");
  }
  EXPECT_THROW(parse_quantity("0.5", Dim::angular_rate), InputError);
  EXPECT_THROW(parse_quantity("1", Dim::angular_acceleration), InputError);
  // Zero is zero in every unit.
  EXPECT_EQ(parse_quantity("0", Dim::angle), 0.0);
  EXPECT_EQ(parse_quantity("-0.0", Dim::angular_rate), 0.0);
  EXPECT_EQ(parse_quantity("0.5 rad", Dim::angle), 0.5);
}

TEST(Quantity, ValuesAreFiniteAfterTheirConversion) {
  const SourceLocation where{"m.yaml", 3, "launch.site.altitude"};
  try {
    parse_quantity("1e308 km", Dim::length, where);
    ADD_FAILURE() << "an infinite length was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "m.yaml:3: launch.site.altitude: '1e308 km' is not a finite number once "
                 "converted to SI (m)");
  }
  EXPECT_THROW(parse_quantity("1e308 slug*ft^2", Dim::inertia), InputError);
  EXPECT_THROW(parse_quantity("-1e308 MN"), InputError);  // without an expected dimension too
  EXPECT_THROW(in_unit_si(1e306, parse_unit("km"), "1e306 km", where), InputError);
  EXPECT_EQ(in_unit_si(2.0, parse_unit("km"), "2 km", where), 2000.0);
}

TEST(Quantity, EveryDimensionHasALargestMagnitude) {
  EXPECT_EQ(largest_accepted_si(Dim::length), 1.0e10);
  EXPECT_EQ(largest_accepted_si(Dim::mass), 1.0e9);
  EXPECT_EQ(largest_accepted_si(Dim::angular_rate), 1.0e3);
  EXPECT_EQ(largest_accepted_si(Dim::mass * Dim::time), 1.0e12);  // no name: the shared bound
  EXPECT_EQ(parse_quantity("1e7 km", Dim::length), 1.0e10);       // at the bound: accepted
  try {
    parse_quantity("2e7 km", Dim::length, SourceLocation{"m.yaml", 4, "phases[0].end.altitude"});
    ADD_FAILURE() << "2e10 m was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "m.yaml:4: phases[0].end.altitude: '2e7 km' is 2e+10 m: beyond the largest "
                 "length accepted, 1e+10 m (1e+07 km) (docs/units.md)");
  }
  EXPECT_THROW(parse_quantity("1e300 deg/s", Dim::angular_rate), InputError);
  EXPECT_THROW(parse_quantity("-1e13", Dim::dimensionless), InputError);
}

TEST(Quantity, ExactSiUnitsReadBackBitForBit) {
  EXPECT_EQ(exact_si_unit("16 deg"), "rad");
  EXPECT_EQ(exact_si_unit("3 deg/s"), "rad/s");
  EXPECT_EQ(exact_si_unit("0.1 slug*ft^2"), "kg*m^2");
  EXPECT_EQ(exact_si_unit("2 Hz"), "Hz");
  EXPECT_EQ(exact_si_unit("280"), "");
  const double value = 0.27925268031909273;
  EXPECT_EQ(parse_quantity(exact_text(value, "rad"), Dim::angle), value);
  EXPECT_EQ(exact_text(value, ""), "0.27925268031909273");
}

TEST(Quantity, AngleIsItsOwnDimension) {
  EXPECT_EQ(parse_quantity("2 rev/s").dim, Dim::angular_rate);
  EXPECT_EQ(parse_quantity("1 deg/s^2").dim, Dim::angular_acceleration);
  EXPECT_NE(parse_quantity("2 Hz").dim, Dim::angular_rate);
  EXPECT_THROW(parse_quantity("2 Hz", Dim::angular_rate), InputError);
  EXPECT_THROW(parse_quantity("1 deg", Dim::dimensionless), InputError);
}

/// The message an InputError carries, or "" if none was thrown.
std::string error_of(const std::string& text, const Dimension& dim) {
  try {
    parse_quantity(text, dim, SourceLocation{"m.yaml", 7, "launch.speed"});
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.where().key, "launch.speed");
    return e.message();
  }
  return "";
}

TEST(Quantity, DimensionMismatchNamesBoth) {
  EXPECT_EQ(error_of("3 kg", Dim::speed), "expected a speed (m/s), got '3 kg' (a mass (kg))");
  EXPECT_EQ(error_of("3 m/s", Dim::acceleration),
            "expected an acceleration (m/s^2), got '3 m/s' (a speed (m/s))");
  EXPECT_EQ(error_of("1 slug*ft^2", Dim::mass),
            "expected a mass (kg), got '1 slug*ft^2' (a moment of inertia (kg*m^2))");
}

TEST(Quantity, MalformedStringsAreErrors) {
  const struct {
    std::string text;
    std::string message_part;
  } cases[] = {
      {"3 furlong", "unknown unit 'furlong'"},
      {"ft 3", "expected a finite number"},
      {"3 m/", "expected a unit after '/'"},
      {"", "empty string"},
      {"   ", "empty string"},
      {"3 m^", "integer exponent"},
      {"3 m^x", "integer exponent"},
      {"3 m^0", "non-zero"},
      {"3 kg m", "expected '*' or '/' between units"},
      {"3 m//s", "expected a unit"},
      {"3 *m", "expected a unit"},
      {"3 m s", "between units"},
      {"3 degC", "temperature must be absolute"},
      {"3 Km", "unknown unit 'Km'"},
      {"3 kft", "unknown unit 'kft'"},
      {"inf m", "finite number"},
      {"nan", "finite number"},
      {"1e400 m", "out of range"},
      {"3.5.2 m", "expected a unit, got '.2 m'"},
      {"3 m)", "unexpected character ')'"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.text, Dim::length);
    EXPECT_NE(message.find(c.message_part), std::string::npos)
        << "'" << c.text << "' gave: " << message;
  }
}

TEST(Quantity, UnknownUnitListsTheAcceptedOnes) {
  const std::string message = error_of("3 furlong", Dim::length);
  EXPECT_NE(message.find("nmi"), std::string::npos) << message;
  EXPECT_NE(message.find("degR"), std::string::npos) << message;
}

TEST(Quantity, ParseUnitGivesFactorAndDimension) {
  const Unit u = parse_unit("ft/s");
  EXPECT_EQ(u.dim, Dim::speed);
  EXPECT_EQ(u.factor_to_si, 0.3048);
  EXPECT_NEAR(parse_unit("slug*ft^2").factor_to_si, 1.3558179483314004, k_rel_factor * 1.36);
  EXPECT_THROW(parse_unit(""), InputError);
}

TEST(Quantity, ParseNumberIsStrict) {
  EXPECT_EQ(parse_number(" 3.5 "), 3.5);
  EXPECT_EQ(parse_number("+2"), 2.0);
  EXPECT_FALSE(parse_number("3 m"));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("+-3"));
}

TEST(Quantity, SiUnitSpelling) {
  EXPECT_EQ(si_unit(Dim::speed), "m/s");
  EXPECT_EQ(si_unit(Dim::inertia), "kg*m^2");
  EXPECT_EQ(si_unit(Dim::frequency), "1/s");
  EXPECT_EQ(si_unit(Dim::force), "kg*m/s^2");
  EXPECT_EQ(si_unit(Dim::dimensionless), "-");
  EXPECT_EQ(describe(Dim::angular_rate), "an angular rate (rad/s)");
  EXPECT_EQ(describe(Dim::force), "a force (N)");
  EXPECT_EQ(describe(Dim::length.pow(4)), "a quantity in m^4");
}

}  // namespace
}  // namespace simspace::io

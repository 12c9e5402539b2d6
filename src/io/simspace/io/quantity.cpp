#include "simspace/io/quantity.hpp"

#include <fmt/ranges.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/text.hpp"
#include "simspace/core/units.hpp"

namespace simspace::io {

namespace {

// Factors not (yet) in core/units.hpp; all exact by definition (NIST SP 811, 2008, B.8/B.9).
constexpr double k_in_m = 0.0254;                                // international inch
constexpr double k_psi_pa = units::k_lbf_n / (k_in_m * k_in_m);  // lbf/in^2
constexpr double k_atm_pa = 101325.0;                            // standard atmosphere
constexpr double k_bar_pa = 1.0e5;

/// One accepted unit symbol. Prefixed forms are separate entries: only those listed are accepted.
struct UnitSymbol {
  std::string_view symbol;
  double factor_to_si;
  Dimension dim;
};

constexpr std::array k_units{
    // length
    UnitSymbol{"m", 1.0, Dim::length},
    UnitSymbol{"km", 1.0e3, Dim::length},
    UnitSymbol{"cm", 1.0e-2, Dim::length},
    UnitSymbol{"mm", 1.0e-3, Dim::length},
    UnitSymbol{"ft", units::k_ft_m, Dim::length},
    UnitSymbol{"in", k_in_m, Dim::length},
    UnitSymbol{"mi", units::k_mi_m, Dim::length},
    UnitSymbol{"nmi", units::k_nmi_m, Dim::length},
    // time
    UnitSymbol{"s", 1.0, Dim::time},
    UnitSymbol{"ms", 1.0e-3, Dim::time},
    UnitSymbol{"min", 60.0, Dim::time},
    UnitSymbol{"h", 3600.0, Dim::time},
    // mass
    UnitSymbol{"kg", 1.0, Dim::mass},
    UnitSymbol{"g", 1.0e-3, Dim::mass},
    UnitSymbol{"t", 1.0e3, Dim::mass},
    UnitSymbol{"lb", units::k_lb_kg, Dim::mass},
    UnitSymbol{"lbm", units::k_lb_kg, Dim::mass},
    UnitSymbol{"slug", units::k_slug_kg, Dim::mass},
    // force
    UnitSymbol{"N", 1.0, Dim::force},
    UnitSymbol{"kN", 1.0e3, Dim::force},
    UnitSymbol{"MN", 1.0e6, Dim::force},
    UnitSymbol{"lbf", units::k_lbf_n, Dim::force},
    // pressure
    UnitSymbol{"Pa", 1.0, Dim::pressure},
    UnitSymbol{"kPa", 1.0e3, Dim::pressure},
    UnitSymbol{"MPa", 1.0e6, Dim::pressure},
    UnitSymbol{"bar", k_bar_pa, Dim::pressure},
    UnitSymbol{"mbar", 100.0, Dim::pressure},
    UnitSymbol{"atm", k_atm_pa, Dim::pressure},
    UnitSymbol{"psf", units::k_psf_pa, Dim::pressure},
    UnitSymbol{"psi", k_psi_pa, Dim::pressure},
    // plane angle
    UnitSymbol{"rad", 1.0, Dim::angle},
    UnitSymbol{"deg", constants::k_deg, Dim::angle},
    UnitSymbol{"rev", constants::k_two_pi, Dim::angle},
    // absolute temperature
    UnitSymbol{"K", 1.0, Dim::temperature},
    UnitSymbol{"degR", units::k_rankine_k, Dim::temperature},
    // derived
    UnitSymbol{"Hz", 1.0, Dim::frequency},
    UnitSymbol{"J", 1.0, Dim::energy},
    UnitSymbol{"W", 1.0, Dim::power},
};

/// Names of the dimensions readers ask for, with their article, for error messages, and the
/// largest magnitude accepted of each (SI; docs/units.md, "Largest values"). Where two names
/// share a dimension (energy and moment) the first is used.
struct DimensionName {
  Dimension dim;
  std::string_view phrase;
  double largest_si;
  std::string_view symbol = {};  // named SI unit, where there is one
};

/// The bound of the dimensions without a name (gains in N*m/rad, coefficients per rad...).
constexpr double k_largest_unnamed_si = 1.0e12;

// The bounds are orders of magnitude above the largest real values: a Saturn V-class launcher
// (3e6 kg, 3.5e7 N, ~1e9 kg*m^2), escape speed (1.1e4 m/s), the Sun's GM (1.3e20 m^3/s^2).
constexpr std::array k_dimension_names{
    DimensionName{Dim::dimensionless, "a plain number", 1.0e12},
    DimensionName{Dim::length, "a length", 1.0e10},
    DimensionName{Dim::mass, "a mass", 1.0e9},
    DimensionName{Dim::time, "a time", 1.0e9},
    DimensionName{Dim::temperature, "an absolute temperature", 1.0e5},
    DimensionName{Dim::angle, "an angle", 100.0 * constants::k_two_pi},  // 100 rev
    DimensionName{Dim::area, "an area", 1.0e6},
    DimensionName{Dim::volume, "a volume", 1.0e9},
    DimensionName{Dim::speed, "a speed", 1.0e6},
    DimensionName{Dim::acceleration, "an acceleration", 1.0e6},
    DimensionName{Dim::frequency, "a frequency", 1.0e6, "Hz"},
    DimensionName{Dim::angular_rate, "an angular rate", 1.0e3},
    DimensionName{Dim::angular_acceleration, "an angular acceleration", 1.0e6},
    DimensionName{Dim::force, "a force", 1.0e9, "N"},
    DimensionName{Dim::pressure, "a pressure", 1.0e9, "Pa"},
    DimensionName{Dim::density, "a density", 1.0e5},
    DimensionName{Dim::mass_flow, "a mass flow", 1.0e7},
    DimensionName{Dim::inertia, "a moment of inertia", 1.0e12},
    DimensionName{Dim::energy, "an energy or moment", 1.0e12, "J, N*m"},
    DimensionName{Dim::power, "a power", 1.0e13, "W"},
    DimensionName{Dim::impulse, "an impulse", 1.0e13},
    DimensionName{Dim::gravitational_parameter, "a gravitational parameter", 1.0e21},
};

const DimensionName* find_name(const Dimension& dim) {
  for (const DimensionName& n : k_dimension_names) {
    if (n.dim == dim) {
      return &n;
    }
  }
  return nullptr;
}

/// The SI unit of `dim` as messages write it: its named unit where it has one ("N", "Pa",
/// "J"), else si_unit ("kg*m^2").
std::string unit_symbol(const Dimension& dim) {
  const DimensionName* n = find_name(dim);
  if (n == nullptr || n->symbol.empty()) return si_unit(dim);
  return std::string(n->symbol.substr(0, n->symbol.find(',')));
}

/// `value_si` with its SI unit, "2e+10 m"; a plain number alone.
std::string si_text(double value_si, const Dimension& dim) {
  return dim == Dim::dimensionless ? fmt::format("{:g}", value_si)
                                   : fmt::format("{:g} {}", value_si, unit_symbol(dim));
}

/// " (1e+07 km)": `value_si` in the unit of the quantity text `written`; "" when that has none,
/// cannot be read or is an SI unit.
std::string in_written_unit(double value_si, std::string_view written) {
  const std::size_t end = written.find_first_not_of("0123456789+-.eE \t");
  if (end == std::string_view::npos) return "";
  const std::string_view unit = trim(written.substr(end));
  try {
    const double factor = parse_unit(unit).factor_to_si;
    return factor == 1.0 ? "" : fmt::format(" ({:g} {})", value_si / factor, unit);
  } catch (const InputError&) {
    return "";
  }
}

/// "a length", or "a quantity in kg*m/s" for a dimension without a name.
std::string phrase_of(const Dimension& dim) {
  const DimensionName* n = find_name(dim);
  return n != nullptr ? std::string(n->phrase) : "a quantity in " + si_unit(dim);
}

std::string accepted_units() {
  std::vector<std::string_view> symbols;
  for (const UnitSymbol& u : k_units) {
    symbols.push_back(u.symbol);
  }
  return fmt::format("{}", fmt::join(symbols, ", "));
}

const UnitSymbol* find_unit(std::string_view symbol) {
  for (const UnitSymbol& u : k_units) {
    if (u.symbol == symbol) {
      return &u;
    }
  }
  return nullptr;
}

/// A value the user wrote, quoted, cut to its first characters and with control bytes
/// escaped (core/text.hpp).
std::string in_quotes(std::string_view text) {
  return quoted_value(text);
}

bool is_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}
bool is_letter(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

/// from_chars takes no leading '+': skip one that is followed by a digit or '.'.
const char* skip_plus(const char* first, const char* last) {
  const bool plus = first != last && *first == '+' && first + 1 != last;
  return plus && (is_digit(first[1]) || first[1] == '.') ? first + 1 : first;
}

/// Reads a unit expression token by token; every error names the whole text being parsed.
class UnitReader {
 public:
  UnitReader(std::string_view unit, std::string_view whole, const SourceLocation& where)
      : rest_(unit), whole_(whole), where_(where) {}

  Unit read() {
    Unit out = reads_unit_one() ? Unit{1.0, Dim::dimensionless} : read_factor();
    skip_space();
    while (!rest_.empty()) {
      const char op = rest_.front();
      if (op != '*' && op != '/') {
        fail(is_letter(op) ? "expected '*' or '/' between units"
                           : "unexpected character '" + std::string(1, op) + "'");
      }
      rest_.remove_prefix(1);
      skip_space();
      if (rest_.empty()) {
        fail(fmt::format("expected a unit after '{}'", op));
      }
      const Unit next = read_factor();
      out = op == '*' ? Unit{out.factor_to_si * next.factor_to_si, out.dim * next.dim}
                      : Unit{out.factor_to_si / next.factor_to_si, out.dim / next.dim};
      skip_space();
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_, what + " in " + in_quotes(whole_));
  }

  /// A numerator of 1, as in "1/km^2" (how si_unit writes a dimension with no numerator):
  /// consumed when followed by '/'.
  bool reads_unit_one() {
    std::string_view after = rest_.substr(rest_.empty() ? 0 : 1);
    while (!after.empty() && is_space(after.front())) after.remove_prefix(1);
    if (rest_.empty() || rest_.front() != '1' || after.empty() || after.front() != '/') {
      return false;
    }
    rest_ = after;
    return true;
  }

  void skip_space() {
    while (!rest_.empty() && is_space(rest_.front())) {
      rest_.remove_prefix(1);
    }
  }

  Unit read_factor() {
    std::size_t n = 0;
    while (n < rest_.size() && is_letter(rest_[n])) {
      ++n;
    }
    if (n == 0) {
      fail(rest_.empty() ? "expected a unit" : "expected a unit, got " + in_quotes(rest_));
    }
    const std::string_view symbol = rest_.substr(0, n);
    rest_.remove_prefix(n);
    const UnitSymbol* unit = find_unit(symbol);
    if (unit == nullptr) {
      if (symbol == "degC" || symbol == "degF" || symbol == "C" || symbol == "F") {
        fail("temperature must be absolute (K or degR), got " + in_quotes(symbol));
      }
      fail("unknown unit " + in_quotes(symbol) + " (accepted: " + accepted_units() + ")");
    }
    const int power = read_power();
    double factor = 1.0;
    for (int i = 0; i < std::abs(power); ++i) {
      factor *= unit->factor_to_si;
    }
    return {power > 0 ? factor : 1.0 / factor, unit->dim.pow(power)};
  }

  int read_power() {
    if (rest_.empty() || rest_.front() != '^') {
      return 1;
    }
    rest_.remove_prefix(1);
    int power = 0;
    const char* first = rest_.data();
    const char* last = rest_.data() + rest_.size();
    if (first != last && *first == '+') {
      ++first;
    }
    const auto [ptr, ec] = std::from_chars(first, last, power);
    if (ec != std::errc{} || power == 0) {
      fail("expected a non-zero integer exponent after '^'");
    }
    rest_.remove_prefix(static_cast<std::size_t>(ptr - rest_.data()));
    return power;
  }

  std::string_view rest_;
  std::string_view whole_;
  const SourceLocation& where_;
};

}  // namespace

std::string si_unit(const Dimension& dim) {
  struct Base {
    int exponent;
    std::string_view symbol;
  };
  const std::array bases{Base{dim.mass, "kg"}, Base{dim.length, "m"}, Base{dim.time, "s"},
                         Base{dim.temperature, "K"}, Base{dim.angle, "rad"}};
  std::vector<std::string> numerator;
  std::vector<std::string> denominator;
  for (const Base& b : bases) {
    if (b.exponent == 0) {
      continue;
    }
    std::vector<std::string>& side = b.exponent > 0 ? numerator : denominator;
    const int magnitude = std::abs(b.exponent);
    side.push_back(magnitude == 1 ? std::string(b.symbol)
                                  : fmt::format("{}^{}", b.symbol, magnitude));
  }
  if (numerator.empty() && denominator.empty()) {
    return "-";
  }
  const std::string top = numerator.empty() ? "1" : fmt::format("{}", fmt::join(numerator, "*"));
  if (denominator.empty()) {
    return top;
  }
  return fmt::format("{}/{}", top, fmt::join(denominator, "*"));
}

std::string describe(const Dimension& dim) {
  if (const DimensionName* n = find_name(dim)) {
    return fmt::format("{} ({})", n->phrase, n->symbol.empty() ? si_unit(dim) : n->symbol);
  }
  return "a quantity in " + si_unit(dim);
}

bool needs_unit(const Dimension& dim) {
  return dim.angle > 0;
}

double largest_accepted_si(const Dimension& dim) {
  const DimensionName* n = find_name(dim);
  return n != nullptr ? n->largest_si : k_largest_unnamed_si;
}

double checked_si(double value_si, const Dimension& dim, std::string_view written,
                  const SourceLocation& where) {
  if (!std::isfinite(value_si)) {
    throw InputError(where, fmt::format("{} is not a finite number once converted to SI ({})",
                                        in_quotes(trim(written)), unit_symbol(dim)));
  }
  const double largest = largest_accepted_si(dim);
  if (!(std::abs(value_si) <= largest)) {
    throw InputError(where, fmt::format("{} is {}: beyond the largest {} accepted, {}{} "
                                        "(docs/units.md)",
                                        in_quotes(trim(written)), si_text(value_si, dim),
                                        phrase_of(dim).substr(phrase_of(dim).find(' ') + 1),
                                        si_text(largest, dim), in_written_unit(largest, written)));
  }
  return value_si;
}

double in_unit_si(double value, const Unit& unit, std::string_view written,
                  const SourceLocation& where) {
  return checked_si(value * unit.factor_to_si, unit.dim, written, where);
}

std::optional<double> parse_number(std::string_view text) {
  const std::string_view body = trim(text);
  const char* first = body.data();
  const char* last = body.data() + body.size();
  first = skip_plus(first, last);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (first == last || ec != std::errc{} || ptr != last || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && is_space(text.back())) {
    text.remove_suffix(1);
  }
  return text;
}

Unit parse_unit(std::string_view text, const SourceLocation& where) {
  return UnitReader(trim(text), text, where).read();
}

namespace {

/// The units to suggest for a quantity of dimension `dim` written without one: "deg or rad"
/// for an angle, "deg/s, rad/s or rev/s" for an angular rate, the SI unit otherwise.
std::string angle_units_hint(const Dimension& dim) {
  if (dim == Dim::angle) return "deg or rad";
  if (dim == Dim::angular_rate) return "deg/s, rad/s or rev/s";
  if (dim == Dim::angular_acceleration) return "deg/s^2 or rad/s^2";
  return "e.g. " + si_unit(dim);
}

/// The number of a quantity's text and the unit expression after it ("" for none).
struct QuantityParts {
  double value = 0.0;
  std::string_view unit;
};

QuantityParts split_quantity(std::string_view text, const SourceLocation& where) {
  const std::string_view body = trim(text);
  if (body.empty()) {
    throw InputError(where, "expected a number with an optional unit, got an empty string");
  }
  const char* first = body.data();
  const char* last = body.data() + body.size();
  first = skip_plus(first, last);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    throw InputError(where, "number out of range in " + in_quotes(text));
  }
  if (ec != std::errc{} || !std::isfinite(value)) {
    throw InputError(where,
                     "expected a finite number with an optional unit, got " + in_quotes(text));
  }
  return {value, trim(std::string_view(ptr, static_cast<std::size_t>(last - ptr)))};
}

}  // namespace

Quantity parse_quantity(std::string_view text, const SourceLocation& where) {
  const QuantityParts parts = split_quantity(text, where);
  if (parts.unit.empty()) {
    return {parts.value, Dim::dimensionless, false};
  }
  const Unit unit = UnitReader(parts.unit, text, where).read();
  const double value_si = parts.value * unit.factor_to_si;
  if (!std::isfinite(value_si)) {
    throw InputError(where, fmt::format("{} is not a finite number once converted to SI ({})",
                                        in_quotes(trim(text)), unit_symbol(unit.dim)));
  }
  return {value_si, unit.dim, true};
}

std::string exact_si_unit(std::string_view text, const SourceLocation& where) {
  const Quantity q = parse_quantity(text, where);
  if (!q.has_unit || q.dim == Dim::dimensionless) {
    return "";
  }
  if (q.dim == Dim::frequency) {
    return "Hz";
  }
  const std::string unit = si_unit(q.dim);
  try {
    (void)parse_unit(unit);
  } catch (const InputError&) {
    return "";
  }
  return unit;
}

std::string exact_text(double value_si, std::string_view unit) {
  return unit.empty() ? fmt::format("{:.17g}", value_si)
                      : fmt::format("{:.17g} {}", value_si, unit);
}

std::string quantity_text(double value_si, const Dimension& dim) {
  if (dim == Dim::angle) {
    return fmt::format("{} deg", value_si / constants::k_deg);
  }
  if (dim == Dim::dimensionless) {
    return fmt::format("{}", value_si);
  }
  if (dim == Dim::frequency) {
    return fmt::format("{} Hz", value_si);
  }
  // The SI unit's spelling, if the unit grammar reads it back; else the plain SI number (which
  // mission files take as SI).
  const std::string unit = si_unit(dim);
  try {
    (void)parse_unit(unit);
    return fmt::format("{} {}", value_si, unit);
  } catch (const InputError&) {
    return fmt::format("{}", value_si);
  }
}

std::string quantity_text(double value_si, const Dimension& dim, const std::string& unit) {
  if (unit.empty()) return quantity_text(value_si, dim);
  return fmt::format("{} {}", value_si / parse_unit(unit).factor_to_si, unit);
}

std::string unit_text(std::string_view text, const SourceLocation& where) {
  return std::string(split_quantity(text, where).unit);
}

double parse_quantity(std::string_view text, const Dimension& expected,
                      const SourceLocation& where) {
  const Quantity q = parse_quantity(text, where);
  if (q.has_unit && q.dim != expected) {
    throw InputError(where, "expected " + describe(expected) + ", got " + in_quotes(trim(text)) +
                                " (" + describe(q.dim) + ")");
  }
  if (!q.has_unit && q.value_si != 0.0 && needs_unit(expected)) {
    throw InputError(
        where, fmt::format("{} needs a unit ({}), got the plain number {}", phrase_of(expected),
                           angle_units_hint(expected), in_quotes(trim(text))));
  }
  return checked_si(q.value_si, expected, text, where);
}

}  // namespace simspace::io

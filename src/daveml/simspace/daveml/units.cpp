#include "simspace/daveml/units.hpp"

#include <array>
#include <numbers>

#include "simspace/core/units.hpp"

namespace simspace::daveml {
namespace {

struct Entry {
  std::string_view name;
  Unit unit;
};

constexpr double k_deg = std::numbers::pi / 180.0;
constexpr double k_ft = units::k_ft_m;
constexpr double k_in = 0.0254;

// The first entry of each SI unit is the spelling simspace writes (dml_spelling).
constexpr std::array k_units{
    Entry{"nd", {1.0, ""}},
    Entry{"", {1.0, ""}},
    Entry{"frac", {1.0, ""}},
    Entry{"fraction", {1.0, ""}},
    Entry{"rad", {1.0, "rad"}},
    Entry{"deg", {k_deg, "rad"}},
    Entry{"_rad", {1.0, "1/rad"}},
    Entry{"_deg", {1.0 / k_deg, "1/rad"}},
    Entry{"rad_s", {1.0, "rad/s"}},
    Entry{"deg_s", {k_deg, "rad/s"}},
    Entry{"m", {1.0, "m"}},
    Entry{"ft", {k_ft, "m"}},
    Entry{"in", {k_in, "m"}},
    Entry{"km", {1000.0, "m"}},
    Entry{"m2", {1.0, "m^2"}},
    Entry{"ft2", {k_ft * k_ft, "m^2"}},
    Entry{"in2", {k_in * k_in, "m^2"}},
    Entry{"m_s", {1.0, "m/s"}},
    Entry{"ft_s", {k_ft, "m/s"}},
    Entry{"kt", {1852.0 / 3600.0, "m/s"}},
    Entry{"kts", {1852.0 / 3600.0, "m/s"}},
    Entry{"m_s2", {1.0, "m/s^2"}},
    Entry{"ft_s2", {k_ft, "m/s^2"}},
    Entry{"kg", {1.0, "kg"}},
    Entry{"slug", {units::k_slug_kg, "kg"}},
    Entry{"lbm", {units::k_lb_kg, "kg"}},
    Entry{"kgm2", {1.0, "kg m^2"}},
    Entry{"kg_m2", {1.0, "kg m^2"}},
    Entry{"slugft2", {units::k_slug_ft2_kg_m2, "kg m^2"}},
    Entry{"slug_ft2", {units::k_slug_ft2_kg_m2, "kg m^2"}},
    Entry{"N", {1.0, "N"}},
    Entry{"lbf", {units::k_lbf_n, "N"}},
    Entry{"Nm", {1.0, "N m"}},
    Entry{"N_m", {1.0, "N m"}},
    Entry{"ftlbf", {units::k_lbf_n * k_ft, "N m"}},
    Entry{"ft_lbf", {units::k_lbf_n * k_ft, "N m"}},
    Entry{"s", {1.0, "s"}},
    Entry{"sec", {1.0, "s"}},
    Entry{"kg_s", {1.0, "kg/s"}},
    Entry{"slug_s", {units::k_slug_kg, "kg/s"}},
    Entry{"lbm_s", {units::k_lb_kg, "kg/s"}},
    Entry{"Pa", {1.0, "Pa"}},
    Entry{"psf", {units::k_psf_pa, "Pa"}},
    Entry{"lbf_ft2", {units::k_psf_pa, "Pa"}},
    Entry{"kg_m3", {1.0, "kg/m^3"}},
    Entry{"slug_ft3", {units::k_slug_ft3_kg_m3, "kg/m^3"}},
    Entry{"K", {1.0, "K"}},
    Entry{"R", {units::k_rankine_k, "K"}},
};

}  // namespace

std::optional<Unit> find_unit(std::string_view units) {
  for (const Entry& e : k_units) {
    if (e.name == units) {
      return e.unit;
    }
  }
  return std::nullopt;
}

std::optional<std::string_view> dml_spelling(std::string_view si) {
  for (const Entry& e : k_units) {
    if (e.unit.si == si && e.unit.factor == 1.0) {
      return e.name;
    }
  }
  return std::nullopt;
}

}  // namespace simspace::daveml

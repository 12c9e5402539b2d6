#include "simspace/vehicle/dave_ml_aero.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

#include "simspace/core/error.hpp"

namespace simspace::vehicle {
namespace {

struct QuantityName {
  std::string_view name;
  AeroQuantity quantity;
  std::string_view si;
};

constexpr std::array<QuantityName, 12> k_quantities{{
    {"mach", AeroQuantity::mach, ""},
    {"alpha", AeroQuantity::alpha, "rad"},
    {"beta", AeroQuantity::beta, "rad"},
    {"alpha_total", AeroQuantity::alpha_total, "rad"},
    {"alpha_p", AeroQuantity::alpha_p, "rad"},
    {"alpha_y", AeroQuantity::alpha_y, "rad"},
    {"altitude", AeroQuantity::altitude, "m"},
    {"airspeed", AeroQuantity::airspeed, "m/s"},
    {"qbar", AeroQuantity::qbar, "Pa"},
    {"p", AeroQuantity::p, "rad/s"},
    {"q", AeroQuantity::q, "rad/s"},
    {"r", AeroQuantity::r, "rad/s"},
}};

}  // namespace

std::optional<AeroQuantity> aero_quantity_from_name(std::string_view name) {
  for (const QuantityName& q : k_quantities) {
    if (q.name == name) return q.quantity;
  }
  return std::nullopt;
}

std::string_view si_unit(AeroQuantity quantity) {
  return k_quantities[static_cast<std::size_t>(quantity)].si;
}

double aero_quantity_value(AeroQuantity quantity, const AeroInput& in) {
  switch (quantity) {
    case AeroQuantity::mach:
      return in.mach;
    case AeroQuantity::alpha:
      return in.alpha_rad;
    case AeroQuantity::beta:
      return in.beta_rad;
    case AeroQuantity::alpha_total:
      return in.alpha_total_rad;
    case AeroQuantity::alpha_p:
      return in.alpha_p_rad;
    case AeroQuantity::alpha_y:
      return in.alpha_y_rad;
    case AeroQuantity::altitude:
      return in.altitude_m;
    case AeroQuantity::airspeed:
      return in.airspeed_m_s;
    case AeroQuantity::qbar:
      return in.qbar_pa;
    case AeroQuantity::p:
      return in.omega_rel_body_rad_s.x();
    case AeroQuantity::q:
      return in.omega_rel_body_rad_s.y();
    case AeroQuantity::r:
      return in.omega_rel_body_rad_s.z();
  }
  return std::nan("");  // unreachable: every enumerator is handled above
}

DaveMlAero::DaveMlAero(DaveMlAeroConfig config)
    : AeroModel(config.name), config_(std::move(config)) {
  const auto& c = config_;
  if (c.program == nullptr) throw InputError(c.name, "a DAVE-ML model without a program");
  const std::size_t n = c.program->slot_count();
  if (n > k_max_slots) {
    throw InputError(c.name, "the DAVE-ML model needs " + std::to_string(n) +
                                 " slots, more than the " + std::to_string(k_max_slots) +
                                 " a flight model keeps");
  }
  const auto bad = [n](std::uint32_t slot) { return slot >= n; };
  if (std::any_of(c.coefficient_slots.begin(), c.coefficient_slots.end(), bad) ||
      std::any_of(c.inputs.begin(), c.inputs.end(), [&](const auto& i) { return bad(i.slot); }) ||
      std::any_of(c.constants.begin(), c.constants.end(),
                  [&](const auto& k) { return bad(k.first); })) {
    throw InputError(c.name, "a slot outside the DAVE-ML program");
  }
  const BodyAxisGeometry& g = c.geometry;
  for (const double v : {g.reference_area_m2, g.span_m, g.chord_m}) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw InputError(c.name, "the reference area, span and chord must be finite and > 0");
    }
  }
  if (!g.moment_reference_body_m.allFinite()) {
    throw InputError(c.name, "the moment reference point must be finite");
  }
}

BodyAxisCoefficients DaveMlAero::coefficients(const AeroInput& input) const {
  std::array<double, k_max_slots> buffer;
  const std::span<double> slots(buffer.data(), config_.program->slot_count());
  config_.program->reset(slots);
  for (const auto& [slot, value] : config_.constants) slots[slot] = value;
  for (const DaveMlAeroInput& i : config_.inputs) {
    slots[i.slot] = aero_quantity_value(i.quantity, input) * i.scale;
  }
  config_.program->run(slots);
  const auto& k = config_.coefficient_slots;
  return BodyAxisCoefficients{slots[k[0]], slots[k[1]], slots[k[2]],
                              slots[k[3]], slots[k[4]], slots[k[5]]};
}

AeroOutput DaveMlAero::do_evaluate(const AeroInput& input) const {
  return body_axis_output(coefficients(input), config_.geometry, input);
}

}  // namespace simspace::vehicle

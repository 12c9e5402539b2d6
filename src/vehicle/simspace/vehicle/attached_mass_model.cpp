#include "simspace/vehicle/attached_mass_model.hpp"

#include <algorithm>

namespace simspace::vehicle {
namespace {

/// J of a rigid part: its inertia moved to the body origin.
Mat3 inertia_about_origin(const MassProperties& part) {
  return part.inertia_cg_body_kg_m2 + parallel_axis_term(part.mass_kg, part.cg_body_m);
}

}  // namespace

AttachedMassModel::AttachedMassModel(const Vehicle& vehicle, const AttachedSet& attached)
    : vehicle_(&vehicle) {
  auto add_fixed = [this](const MassProperties& part) {
    fixed_.mass_kg += part.mass_kg;
    fixed_.first_moment_kg_m += part.mass_kg * part.cg_body_m;
    fixed_.inertia_origin_kg_m2 += inertia_about_origin(part);
  };
  for (std::size_t s = 0; s < vehicle.stage_count(); ++s) {
    if (!attached.stage(s)) continue;
    const StageConfig& stage = vehicle.stage(s);
    if (stage.mass_table) {
      table_stages_.push_back(s);
      continue;
    }
    add_fixed(stage.dry);
    const MassProperties& full = stage.propellant;
    if (full.mass_kg > 0.0) {
      tanks_.push_back({s, full.mass_kg, full.cg_body_m,
                        full.inertia_cg_body_kg_m2 / full.mass_kg +
                            parallel_axis_term(1.0, full.cg_body_m)});
    }
  }
  for (std::size_t i = 0; i < vehicle.item_count(); ++i) {
    if (attached.item(i)) add_fixed(vehicle.item(i).mass);
  }
}

double AttachedMassModel::left_kg(const Tank& tank,
                                  std::span<const double> propellant_left_kg) const {
  const double left = propellant_left_kg[tank.index];
  return left > 0.0 ? std::min(left, tank.capacity_kg) : 0.0;
}

MassProperties AttachedMassModel::mass_properties(
    std::span<const double> propellant_left_kg) const {
  Sums sum = fixed_;
  for (const Tank& tank : tanks_) {
    const double left = left_kg(tank, propellant_left_kg);
    sum.mass_kg += left;
    sum.first_moment_kg_m += left * tank.cg_body_m;
    sum.inertia_origin_kg_m2 += left * tank.inertia_origin_per_kg;
  }
  for (std::size_t s : table_stages_) {
    const StageConfig& stage = vehicle_->stage(s);
    const double capacity = stage.propellant.mass_kg;
    const double left = std::clamp(propellant_left_kg[s], 0.0, capacity);
    const MassProperties part =
        stage_table_at(*stage.mass_table, capacity - left, stage.dry.mass_kg + left);
    sum.mass_kg += part.mass_kg;
    sum.first_moment_kg_m += part.mass_kg * part.cg_body_m;
    sum.inertia_origin_kg_m2 += inertia_about_origin(part);
  }
  MassProperties out;
  if (!(sum.mass_kg > 0.0)) return out;
  out.mass_kg = sum.mass_kg;
  out.cg_body_m = sum.first_moment_kg_m / sum.mass_kg;
  const Mat3 inertia = sum.inertia_origin_kg_m2 - parallel_axis_term(sum.mass_kg, out.cg_body_m);
  out.inertia_cg_body_kg_m2 = 0.5 * (inertia + inertia.transpose());
  return out;
}

MassPropertiesRate AttachedMassModel::rate(std::span<const double> propellant_left_kg,
                                           std::span<const double> propellant_rate_kg_s,
                                           double total_mass_kg,
                                           const Vec3& total_cg_body_m) const {
  MassPropertiesRate out;
  if (!(total_mass_kg > 0.0)) return out;
  Sums d;  // M', F', J'
  for (const Tank& tank : tanks_) {
    if (!(left_kg(tank, propellant_left_kg) > 0.0)) continue;  // an empty tank has no flow
    const double mdot = propellant_rate_kg_s[tank.index];
    d.mass_kg += mdot;
    d.first_moment_kg_m += mdot * tank.cg_body_m;
    d.inertia_origin_kg_m2 += mdot * tank.inertia_origin_per_kg;
  }
  for (std::size_t s : table_stages_) {
    const StageConfig& stage = vehicle_->stage(s);
    const double capacity = stage.propellant.mass_kg;
    const double raw_left = propellant_left_kg[s];
    if (!(capacity > 0.0 && raw_left > 0.0)) continue;
    const double left = std::min(raw_left, capacity);
    const double mdot = propellant_rate_kg_s[s];
    const MassProperties part =
        stage_table_at(*stage.mass_table, capacity - left, stage.dry.mass_kg + left);
    const auto [cg_slope, inertia_slope] = stage_table_slope(*stage.mass_table, capacity - left);
    const Vec3 cg_rate = -mdot * cg_slope;  // d consumed / dt = -mdot
    d.mass_kg += mdot;
    d.first_moment_kg_m += mdot * part.cg_body_m + part.mass_kg * cg_rate;
    d.inertia_origin_kg_m2 += -mdot * inertia_slope + parallel_axis_term(mdot, part.cg_body_m) +
                              parallel_axis_rate_term(part.mass_kg, part.cg_body_m, cg_rate);
  }
  const Vec3& c = total_cg_body_m;
  out.mass_rate_kg_s = d.mass_kg;
  out.cg_rate_body_m_s = (d.first_moment_kg_m - d.mass_kg * c) / total_mass_kg;
  out.inertia_rate_body_kg_m2_s = d.inertia_origin_kg_m2 - parallel_axis_term(d.mass_kg, c) -
                                  parallel_axis_rate_term(total_mass_kg, c, out.cg_rate_body_m_s);
  return out;
}

}  // namespace simspace::vehicle

#include "simspace/vehicle/attached_mass_model.hpp"

#include <algorithm>

namespace simspace::vehicle {

AttachedMassModel::AttachedMassModel(const Vehicle& vehicle, const AttachedSet& attached)
    : vehicle_(&vehicle) {
  for (std::size_t s = 0; s < vehicle.stage_count(); ++s) {
    if (!attached.stage(s)) continue;
    const StageConfig& stage = vehicle.stage(s);
    if (stage.mass_table) {
      table_stages_.push_back(s);
      continue;
    }
    fixed_.add(stage.dry);
    const MassProperties& full = stage.propellant;
    if (full.mass_kg > 0.0) {
      tanks_.push_back({s, full.mass_kg, full.cg_body_m,
                        full.inertia_cg_body_kg_m2 / full.mass_kg +
                            parallel_axis_term(1.0, full.cg_body_m)});
    }
  }
  for (std::size_t i = 0; i < vehicle.item_count(); ++i) {
    if (attached.item(i)) fixed_.add(vehicle.item(i).mass);
  }
}

double AttachedMassModel::left_kg(const Tank& tank,
                                  std::span<const double> propellant_left_kg) const {
  const double left = propellant_left_kg[tank.index];
  return left > 0.0 ? std::min(left, tank.capacity_kg) : 0.0;
}

MassProperties AttachedMassModel::table_stage(std::size_t s, double left) const {
  const StageConfig& stage = vehicle_->stage(s);
  return stage_table_at(*stage.mass_table, stage.propellant.mass_kg - left,
                        stage.dry.mass_kg + left);
}

MassProperties AttachedMassModel::mass_properties(
    std::span<const double> propellant_left_kg) const {
  MassAccumulator acc = fixed_;
  for (const Tank& tank : tanks_) {
    acc.add_scaled(left_kg(tank, propellant_left_kg), tank.cg_body_m, tank.inertia_origin_per_kg);
  }
  for (std::size_t s : table_stages_) {
    const double capacity = vehicle_->stage(s).propellant.mass_kg;
    acc.add(table_stage(s, std::clamp(propellant_left_kg[s], 0.0, capacity)));
  }
  return acc.result();
}

MassPropertiesRate AttachedMassModel::rate(std::span<const double> propellant_left_kg,
                                           std::span<const double> propellant_rate_kg_s,
                                           double total_mass_kg,
                                           const Vec3& total_cg_body_m) const {
  MassPropertiesRate out;
  if (!(total_mass_kg > 0.0)) return out;
  Rates d;
  for (const Tank& tank : tanks_) {
    if (!(left_kg(tank, propellant_left_kg) > 0.0)) continue;  // an empty tank has no flow
    const double mdot = propellant_rate_kg_s[tank.index];
    d.mass_kg_s += mdot;
    d.first_moment_kg_m_s += mdot * tank.cg_body_m;
    d.inertia_origin_kg_m2_s += mdot * tank.inertia_origin_per_kg;
  }
  for (std::size_t s : table_stages_) {
    const StageConfig& stage = vehicle_->stage(s);
    const double capacity = stage.propellant.mass_kg;
    const double raw_left = propellant_left_kg[s];
    if (!(capacity > 0.0 && raw_left > 0.0)) continue;
    const double left = std::min(raw_left, capacity);
    const double mdot = propellant_rate_kg_s[s];
    const MassProperties part = table_stage(s, left);
    const auto [cg_slope, inertia_slope] = stage_table_slope(*stage.mass_table, capacity - left);
    const Vec3 cg_rate = -mdot * cg_slope;  // d consumed / dt = -mdot
    d.mass_kg_s += mdot;
    d.first_moment_kg_m_s += mdot * part.cg_body_m + part.mass_kg * cg_rate;
    d.inertia_origin_kg_m2_s += -mdot * inertia_slope + parallel_axis_term(mdot, part.cg_body_m) +
                              parallel_axis_rate_term(part.mass_kg, part.cg_body_m, cg_rate);
  }
  const Vec3& c = total_cg_body_m;
  out.mass_rate_kg_s = d.mass_kg_s;
  out.cg_rate_body_m_s = (d.first_moment_kg_m_s - d.mass_kg_s * c) / total_mass_kg;
  out.inertia_rate_body_kg_m2_s = d.inertia_origin_kg_m2_s - parallel_axis_term(d.mass_kg_s, c) -
                                  parallel_axis_rate_term(total_mass_kg, c, out.cg_rate_body_m_s);
  return out;
}

}  // namespace simspace::vehicle

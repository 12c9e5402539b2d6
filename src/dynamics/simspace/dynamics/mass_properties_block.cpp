#include "simspace/dynamics/mass_properties_block.hpp"

#include <array>
#include <span>
#include <utility>

#include "simspace/flow/access.hpp"

namespace simspace::dynamics {

MassPropertiesBlock::MassPropertiesBlock(const FlightVariables& v,
                                         std::shared_ptr<const vehicle::AttachedMassModel> model,
                                         std::size_t tank_count)
    : Block("mass_properties"), v_(v), model_(std::move(model)), tanks_(tank_count) {
  declare_read(v.propellant);
  for (VarId id : {v.mass, v.cg_body, v.inertia_body}) declare_write(id);
}

void MassPropertiesBlock::do_evaluate(double, flow::Workspace& ws) const {
  const vehicle::MassProperties mp =
      model_->mass_properties(ws.view(v_.propellant).first(tanks_));
  ws.scalar(v_.mass) = mp.mass_kg;
  flow::put3(ws, v_.cg_body) = mp.cg_body_m;
  flow::put33(ws, v_.inertia_body) = mp.inertia_cg_body_kg_m2;
}

InertiaRateBlock::InertiaRateBlock(const FlightVariables& v,
                                   std::shared_ptr<const vehicle::AttachedMassModel> model,
                                   std::size_t tank_count)
    : Block("mass_rate"), v_(v), model_(std::move(model)), tanks_(tank_count) {
  for (VarId id : {v.propellant, v.propellant_rate, v.mass, v.cg_body}) declare_read(id);
  declare_write(v.inertia_rate_body);
}

void InertiaRateBlock::do_evaluate(double, flow::Workspace& ws) const {
  const auto prop = ws.view(v_.propellant).first(tanks_);
  const auto rate = ws.view(v_.propellant_rate).first(tanks_);
  std::array<double, vehicle::AttachedSet::k_max_parts> dprop{};
  for (std::size_t i = 0; i < tanks_; ++i) dprop[i] = -rate[i];
  // The mass_properties block has the total mass and cg of this evaluation.
  const vehicle::MassPropertiesRate r =
      model_->rate(prop, std::span<const double>(dprop.data(), tanks_), ws.scalar(v_.mass),
                   flow::get3(ws, v_.cg_body));
  flow::put33(ws, v_.inertia_rate_body) = r.inertia_rate_body_kg_m2_s;
}

}  // namespace simspace::dynamics

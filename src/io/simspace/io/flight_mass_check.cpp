#include "simspace/io/flight_mass_check.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <string>
#include <vector>

#include "simspace/io/loader_support.hpp"
#include "simspace/vehicle/mass_extremes.hpp"

namespace simspace::io {
namespace {

/// Relative tolerance of an invertible tensor (that of vehicle::is_physical_inertia).
constexpr double k_inertia_rel_tol = 1e-9;

/// The names of the attached stages and items.
std::string attached_names(const vehicle::Vehicle& veh, const vehicle::AttachedSet& attached) {
  std::vector<std::string> names;
  for (std::size_t s = 0; s < veh.stage_count(); ++s) {
    if (attached.stage(s)) names.push_back(veh.stage(s).name);
  }
  for (std::size_t i = 0; i < veh.item_count(); ++i) {
    if (attached.item(i)) names.push_back(veh.item(i).name);
  }
  return names.empty() ? std::string("nothing") : fmt::format("{}", fmt::join(names, ", "));
}

/// "stage1 empty, stage2 full, stage3 120 kg left": the load of every attached tank.
std::string describe_loads(const vehicle::Vehicle& veh, const vehicle::AttachedSet& attached,
                           const std::vector<double>& left_kg) {
  std::vector<std::string> loads;
  for (std::size_t s = 0; s < veh.stage_count(); ++s) {
    const double capacity_kg = veh.stage(s).propellant.mass_kg;
    if (!attached.stage(s) || !(capacity_kg > 0.0)) continue;
    const double left = left_kg[s];
    loads.push_back(left <= 0.0 ? veh.stage(s).name + " empty"
                    : left >= capacity_kg
                        ? veh.stage(s).name + " full"
                        : fmt::format("{} {:g} kg left", veh.stage(s).name, left));
  }
  return loads.empty() ? std::string("no propellant") : fmt::format("{}", fmt::join(loads, ", "));
}

/// The node to blame for the configuration of phase `p`: the first attached stage's dry `key`
/// (or what replaces it: its dave_ml or mass_table), else the first attached item's, else
/// (nothing is left) the phase's `jettison`.
const ConfigNode& culprit(const ConfigNode& root, std::size_t p,
                          const vehicle::AttachedSet& attached, const char* key) {
  const ConfigNode& vehicle = root.at("vehicle");
  const ConfigNode& stages = vehicle.at("stages");
  for (std::size_t s = 0; s < stages.size(); ++s) {
    if (!attached.stage(s)) continue;
    const ConfigNode& stage = stages.element(s);
    for (const char* replacement : {"dave_ml", "mass_table"}) {
      if (stage.has(replacement)) return stage.at(replacement);
    }
    const ConfigNode& dry = stage.at("dry");
    return dry.has(key) ? dry.at(key) : dry;
  }
  const ConfigNode* items = vehicle.find("items");
  for (std::size_t i = 0; items != nullptr && i < items->size(); ++i) {
    if (!attached.item(i)) continue;
    const ConfigNode& item = items->element(i);
    return item.has(key) ? item.at(key) : item;
  }
  return root.at("phases").element(p).at("jettison");
}

/// The checks of one configuration, first flown in phase `p`.
void check_configuration(const sim::MissionConfig& mission, const ConfigNode& root, std::size_t p,
                         const vehicle::AttachedSet& attached) {
  const vehicle::Vehicle& veh = *mission.vehicle;
  const vehicle::MassExtremes x = vehicle::mass_extremes(veh, attached, k_inertia_rel_tol);
  const std::string where = fmt::format(
      "in phase '{}' (attached: {}{})", mission.phases[p].name, attached_names(veh, attached),
      mission.phases[p].jettison.empty()
          ? ""
          : fmt::format("; jettisoned there: {}", fmt::join(mission.phases[p].jettison, ", ")));
  if (!(x.least_mass_kg > 0.0)) {
    fail_at(culprit(root, p, attached, "mass"),
            fmt::format("the vehicle's mass with its tanks empty is {:g} kg {}: a flight divides "
                        "by its mass, which must stay > 0; give the structure a mass",
                        x.least_mass_kg, where));
  }
  if (mission.simulation.dof != sim::Dof::six ||
      vehicle::is_invertible_inertia(x.principal_kg_m2, k_inertia_rel_tol)) {
    return;
  }
  const Vec3& i = x.principal_kg_m2;
  fail_at(culprit(root, p, attached, "inertia"),
          fmt::format("in 6-DOF the vehicle's inertia tensor must be positive definite at every "
                      "instant; {} with {} its principal moments are {:g}, {:g}, {:g} kg*m^2{}: "
                      "give the parts an inertia {{xx, yy, zz}}, or fly in 3-DOF (--dof 3)",
                      where, describe_loads(veh, attached, x.left_kg), i(0), i(1), i(2),
                      x.every_corner ? "" : " (not every load searched: too many tanks)"));
}

}  // namespace

void check_flight_mass(const sim::MissionConfig& mission, const ConfigNode& root) {
  const vehicle::Vehicle& veh = *mission.vehicle;
  vehicle::AttachedSet attached = veh.all_attached();
  std::vector<vehicle::AttachedSet> checked;
  for (std::size_t p = 0; p < mission.phases.size(); ++p) {
    for (const std::string& name : mission.phases[p].jettison) {
      const vehicle::Vehicle::Part part = veh.part(name);
      if (part.kind == vehicle::Vehicle::Part::Kind::stage) {
        attached.set_stage(part.index, false);
      } else {
        attached.set_item(part.index, false);
      }
    }
    if (std::find(checked.begin(), checked.end(), attached) != checked.end()) continue;
    checked.push_back(attached);
    check_configuration(mission, root, p, attached);
  }
}

}  // namespace simspace::io

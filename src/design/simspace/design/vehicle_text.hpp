#pragma once
/// The vehicle file of a design (docs/design.md, "The written vehicle"): the stages of the
/// requirements with the masses a level chose, laid out along the body axis and given the
/// mass properties, motors and aerodynamics a 6-DOF flight needs, as vehicle.yaml text in the
/// normal format (docs/vehicle.md), with units.
///
/// Layout (body x forward from the first stage's nozzle exit plane): each stage is a cylinder
/// of its diameter whose propellant column is mp / (rho pi r^2) long, with 0.15 of that and
/// 0.4 diameters of skirts, domes and interstage; items sit above the top stage, the payload
/// last. Dry structure: a thin shell (Ixx = m r^2, Iyy = m (r^2/2 + L^2/12)); propellant: a
/// full cylinder (Ixx = m r^2/2, Iyy = m (r^2/4 + L^2/12)). A solid burns its thrust shape,
/// scaled so that thrust at ignition is T/W g0 m0 and the vacuum impulse g0 Isp mp; a liquid
/// engine gives T/W g0 m0 in vacuum at its Isp. Aerodynamics: one `rocket` model per stack
/// (stackK: stages K..n and what is above them) on the widest diameter, an engineering
/// axial-force shape of a blunt-nosed launcher and a body normal-force slope of 2.5 per rad
/// with the centre of pressure at 70 % of the stack's length from its base (ESTIMATED values,
/// as the SLV-3 and Delta II examples estimate theirs).

#include <string>
#include <vector>

#include "simspace/design/requirements.hpp"

namespace simspace::design {

/// A stage's masses as a level chose them.
struct StageMasses {
  double propellant_kg = 0.0;
  double structure_kg = 0.0;
  /// The motor as sized, when fixed (level 3 keeps the level-2 vehicle's): a solid's burn time
  /// [s] (its thrust then follows the load: impulse g0 Isp mp), a liquid's vacuum thrust [N]
  /// (its burn time follows). 0: from the thrust-to-weight ratio at ignition.
  double burn_time_s = 0.0;
  double vacuum_thrust_n = 0.0;
};

/// `stages` with each motor's burn time (solid) or vacuum thrust (liquid) fixed at the values
/// the thrust-to-weight ratios give them for these masses.
std::vector<StageMasses> with_fixed_motors(const DesignRequirements& req,
                                           std::vector<StageMasses> stages, double payload_kg);

/// The reference area of the vehicle [m^2]: the cross-section of its widest stage.
double reference_area_m2(const DesignRequirements& req);

/// The mass of the vehicle at stage `i`'s ignition [kg]: its stages from i up, the payload and
/// the items not jettisoned with a stage below i.
double ignition_mass_kg(const std::vector<StageMasses>& stages, std::size_t i,
                        const DesignRequirements& req, double payload_kg);

/// The vehicle.yaml text of the design.
std::string vehicle_text(const DesignRequirements& req, const std::vector<StageMasses>& stages,
                         double payload_kg, const std::string& level);

}  // namespace simspace::design

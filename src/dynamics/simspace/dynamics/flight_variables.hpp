#pragma once
/// The flight variables: the vocabulary in which the effects of a flight read and write one
/// another's results (paper §2.6, the set M). Each is declared once, with its name, SI unit and
/// a description naming its frame (flight_variables.cpp); `simspace plan` lists which block
/// reads and writes each.

#include "simspace/flow/variables.hpp"

namespace simspace::dynamics {

using flow::VarId;

/// Handles of the flight variables. Those of the rotational motion (attitude, body rate,
/// gimbal and their derivatives) are valid only when declare_rotational_variables was called:
/// a 3-DOF flight has none.
struct FlightVariables {
  // integrator state (known at the start of every evaluation: the set I_0 of §2.6)
  VarId t_phase, r_eci, v_eci, q_body_from_eci, omega_body, propellant, gimbal;
  // earth-relative kinematics
  VarId r_ecef, v_ecef, latitude, longitude, altitude, dcm_ned_from_eci, v_ned;
  // atmosphere, wind, air data
  VarId temperature, pressure, density, speed_of_sound, wind_ned, v_air_ned, airspeed, mach, qbar;
  // attitude and incidence
  VarId dcm_body_from_eci, v_air_body, alpha, beta, alpha_p, alpha_y, alpha_total, omega_air_body;
  // mass and propulsion
  VarId mass, cg_body, inertia_body, inertia_rate_body, thrust_force_body, thrust_moment_body,
      thrust, mass_flow, jet_exit_body, propellant_rate;
  // forces and moments
  VarId aero_force_body, aero_moment_body, aero_moment_rate_free_body, aero_moment_per_rate,
      wind_rate_ned, incidence_rates, gravity_eci, cmd_dcm_body_from_eci, cmd_omega_body,
      control_force_body, control_moment_body, jet_force_body, jet_moment_body;
  // derivatives
  VarId d_r, d_v, d_q, d_omega, d_propellant, d_gimbal;
};

/// Declares in `registry` the translational integrator state (clock, position, velocity, one
/// propellant mass per tank: `tanks`, at least 1) and every derived variable, and returns
/// their handles. The derivatives are declared after everything else (declare_derivatives), so
/// that they fill one contiguous range at the end of the workspace.
FlightVariables declare_flight_variables(flow::VariableRegistry& registry, int tanks);
/// Declares the state of the rotational motion: attitude quaternion, body rate, gimbal angles.
void declare_rotational_state(flow::VariableRegistry& registry, FlightVariables& v);
/// Declares the derivatives of the translational state (after every other variable).
void declare_derivatives(flow::VariableRegistry& registry, FlightVariables& v);
/// Declares the derivatives of the rotational state (after declare_derivatives).
void declare_rotational_derivatives(flow::VariableRegistry& registry, FlightVariables& v);

}  // namespace simspace::dynamics

#include "simspace/sim/flight_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/dynamics/air_data.hpp"
#include "simspace/dynamics/incidence_rates.hpp"
#include "simspace/dynamics/rigid_body.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/rotations.hpp"
#include "simspace/vehicle/attached_mass_model.hpp"

namespace simspace::sim {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

using MapV3 = Eigen::Map<Vec3>;
using MapM3 = Eigen::Map<Mat3>;

Eigen::Map<const Vec3> get3(const Workspace& ws, VarId id) {
  return Eigen::Map<const Vec3>(ws.view(id).data());
}
Eigen::Map<const Mat3> get33(const Workspace& ws, VarId id) {
  return Eigen::Map<const Mat3>(ws.view(id).data());
}
MapV3 put3(Workspace& ws, VarId id) {
  return MapV3(ws.view(id).data());
}
MapM3 put33(Workspace& ws, VarId id) {
  return MapM3(ws.view(id).data());
}

/// A block whose computation is a function; its reads and writes are declared at
/// construction like any other block's.
class FunctionBlock final : public Block {
 public:
  using Function = std::function<void(double, Workspace&)>;
  FunctionBlock(std::string name, std::initializer_list<VarId> reads,
                std::initializer_list<VarId> writes, Function fn)
      : Block(std::move(name)), fn_(std::move(fn)) {
    for (VarId id : reads) declare_read(id);
    for (VarId id : writes) declare_write(id);
  }

 private:
  void do_evaluate(double t_s, Workspace& ws) const override { fn_(t_s, ws); }
  Function fn_;
};

FlightVariables declare(VariableRegistry& reg, bool six_dof, int tanks) {
  FlightVariables v;
  auto s = [&](const char* name, const char* unit, const char* doc) {
    return reg.add(name, 1, unit, doc);
  };
  auto v3 = [&](const char* name, const char* unit, const char* doc) {
    return reg.add(name, 3, unit, doc);
  };
  auto m3 = [&](const char* name, const char* unit, const char* doc) {
    return reg.add(name, 9, unit, doc);
  };
  const int n = std::max(tanks, 1);
  v.t_phase = s("t_phase_s", "s", "time since the start of the current phase");
  v.r_eci = v3("r_eci_m", "m", "position of the body reference point, ECI");
  v.v_eci = v3("v_eci_m_s", "m/s", "inertial velocity, ECI");
  if (six_dof) {
    v.q_body_from_eci = reg.add("q_body_from_eci", 4, "1", "attitude quaternion (w, x, y, z)");
    v.omega_body = v3("omega_body_rad_s", "rad/s", "body rate relative to ECI, body axes");
  }
  v.propellant = reg.add("propellant_kg", n, "kg", "propellant left, one per stage tank");
  if (six_dof) {
    v.gimbal = reg.add("gimbal_rad", 2, "rad", "thrust-vector gimbal angles (pitch, yaw)");
  }
  v.r_ecef = v3("r_ecef_m", "m", "position, ECEF");
  v.v_ecef = v3("v_ecef_m_s", "m/s", "earth-relative velocity, ECEF");
  v.latitude = s("latitude_rad", "rad", "geodetic latitude");
  v.longitude = s("longitude_rad", "rad", "longitude, east positive");
  v.altitude = s("altitude_m", "m", "geometric altitude above the ellipsoid");
  v.dcm_ned_from_eci = m3("dcm_ned_from_eci", "1", "ECI -> local NED rotation");
  v.v_ned = v3("v_ned_m_s", "m/s", "earth-relative velocity, local NED");
  v.temperature = s("temperature_k", "K", "ambient temperature");
  v.pressure = s("pressure_pa", "Pa", "ambient pressure");
  v.density = s("density_kg_m3", "kg/m^3", "ambient density");
  v.speed_of_sound = s("speed_of_sound_m_s", "m/s", "speed of sound");
  v.wind_ned = v3("wind_ned_m_s", "m/s", "air velocity relative to the earth, local NED");
  v.v_air_ned = v3("v_air_ned_m_s", "m/s", "velocity relative to the air, local NED (eq. 9)");
  v.airspeed = s("airspeed_m_s", "m/s", "speed relative to the air (eq. 10)");
  v.mach = s("mach", "1", "Mach number");
  v.qbar = s("qbar_pa", "Pa", "dynamic pressure");
  v.dcm_body_from_eci = m3("dcm_body_from_eci", "1", "ECI -> body rotation (attitude)");
  v.v_air_body = v3("v_air_body_m_s", "m/s", "velocity relative to the air, body axes");
  v.alpha = s("alpha_rad", "rad", "angle of attack atan2(w, u)");
  v.beta = s("beta_rad", "rad", "sideslip asin(v / V)");
  v.alpha_p = s("alpha_p_rad", "rad", "pitch incidence (eq. 11)");
  v.alpha_y = s("alpha_y_rad", "rad", "yaw incidence (eq. 11)");
  v.alpha_total = s("alpha_total_rad", "rad", "total incidence (eq. 12)");
  v.omega_air_body = v3("omega_air_body_rad_s", "rad/s", "body rate relative to the air (eq. 3)");
  v.mass = s("mass_kg", "kg", "vehicle mass");
  v.cg_body = v3("cg_body_m", "m", "centre of mass, body axes from the reference point");
  v.inertia_body = m3("inertia_body_kg_m2", "kg m^2", "inertia about the cg, body axes");
  v.inertia_rate_body = m3("inertia_rate_body_kg_m2_s", "kg m^2/s", "d(inertia)/dt");
  v.thrust_force_body = v3("thrust_force_body_n", "N", "total thrust force, body axes");
  v.thrust_moment_body = v3("thrust_moment_body_nm", "N m", "thrust moment about the cg");
  v.thrust = s("thrust_n", "N", "total thrust magnitude");
  v.mass_flow = s("mass_flow_kg_s", "kg/s", "total propellant flow");
  v.jet_exit_body = v3("jet_exit_body_m", "m", "flow-weighted thrust point, body axes");
  v.propellant_rate = reg.add("propellant_rate_kg_s", n, "kg/s", "flow out of each tank");
  v.aero_force_body = v3("aero_force_body_n", "N", "aerodynamic force, body axes");
  v.aero_moment_body = v3("aero_moment_body_nm", "N m", "aerodynamic moment about the cg");
  v.aero_moment_rate_free_body = v3("aero_moment_rate_free_body_nm", "N m",
                                    "aerodynamic moment without its incidence-rate terms");
  v.aero_moment_per_rate = reg.add("aero_moment_per_incidence_rate_nm_s", 9, "N m s",
                                   "d(aero moment)/d(alpha_dot, alpha_y_dot, beta_dot), columns");
  v.wind_rate_ned = v3("wind_rate_ned_m_s2", "m/s^2", "rate of the wind along the path, NED");
  v.incidence_rates = v3("incidence_rates_rad_s", "rad/s",
                         "d/dt of (alpha_p, alpha_y, beta) (eq. 15)");
  v.gravity_eci = v3("gravity_eci_m_s2", "m/s^2", "gravitational acceleration, ECI");
  v.cmd_dcm_body_from_eci = m3("cmd_dcm_body_from_eci", "1", "commanded attitude");
  v.cmd_omega_body = v3("cmd_omega_body_rad_s", "rad/s", "commanded body rate");
  v.control_force_body = v3("control_force_body_n", "N", "control force, body axes");
  v.control_moment_body = v3("control_moment_body_nm", "N m", "control moment about the cg");
  v.jet_force_body = v3("jet_force_body_n", "N", "jet-damping force (eq. 26)");
  v.jet_moment_body = v3("jet_moment_body_nm", "N m", "jet-damping moment (eq. 26)");
  // Undefined in vacuum (no medium): NaN there, skipped by the run's finiteness checks.
  reg.allow_undefined(v.temperature);
  reg.allow_undefined(v.speed_of_sound);
  reg.allow_undefined(v.mach);
  // The derivatives come last: FlightSystem checks them as one contiguous range.
  v.d_r = v3("d_r_eci_m_s", "m/s", "derivative of r_eci");
  v.d_v = v3("d_v_eci_m_s2", "m/s^2", "derivative of v_eci");
  if (six_dof) {
    v.d_q = reg.add("d_q_body_from_eci", 4, "1/s", "derivative of the attitude quaternion");
    v.d_omega = v3("d_omega_body_rad_s2", "rad/s^2", "derivative of omega_body");
  }
  v.d_propellant = reg.add("d_propellant_kg_s", n, "kg/s", "derivative of propellant_kg");
  if (six_dof) {
    v.d_gimbal = reg.add("d_gimbal_rad_s", 2, "rad/s", "gimbal actuator rates");
  }
  return v;
}

/// Time since ignition [s] of a motor ignited at t_ign_s, evaluated at t_s. A solid motor's
/// burnout is scheduled by the run at SolidMotor::burnout_time_s, as here; at that instant
/// t_s - t_ign_s may round one unit above the burn time, which would read as burned out. Up to
/// the scheduled instant the time is therefore capped at the burn time.
double time_since_ignition_s(const vehicle::Motor& motor, double t_s, double t_ign_s) {
  const double elapsed_s = t_s - t_ign_s;
  const vehicle::SolidMotor* solid = motor.solid();
  if (!solid || t_s > solid->burnout_time_s(t_ign_s)) return elapsed_s;
  return std::min(elapsed_s, solid->burn_time_s());
}

/// Speed of sound where the atmosphere model does not define one (US76 above 86 km): the
/// ideal-gas value with the local mean molecular weight.
double speed_of_sound_or_ideal_gas(const env::AtmosphereSample& s) {
  if (std::isfinite(s.speed_of_sound_m_s)) return s.speed_of_sound_m_s;
  return env::ideal_gas_speed_of_sound_m_s(s.temperature_k, s.molecular_weight_kg_kmol);
}

/// The non-gravitational force on the vehicle in body axes [N]: thrust, aerodynamics, control
/// and jet damping (6-DOF; the last two are zero in 3-DOF, where no block writes them).
Vec3 non_gravitational_force_body(const FlightVariables& v, const Workspace& ws, bool six_dof) {
  Vec3 force = get3(ws, v.thrust_force_body) + get3(ws, v.aero_force_body);
  if (six_dof) force += get3(ws, v.control_force_body) + get3(ws, v.jet_force_body);
  return force;
}

vehicle::AeroInput aero_input(const FlightVariables& v, const Workspace& ws, bool six_dof) {
  vehicle::AeroInput in;
  in.mach = ws.scalar(v.mach);
  in.alpha_rad = ws.scalar(v.alpha);
  in.beta_rad = ws.scalar(v.beta);
  in.alpha_p_rad = ws.scalar(v.alpha_p);
  in.alpha_y_rad = ws.scalar(v.alpha_y);
  in.alpha_total_rad = ws.scalar(v.alpha_total);
  in.qbar_pa = ws.scalar(v.qbar);
  in.airspeed_m_s = ws.scalar(v.airspeed);
  in.omega_rel_body_rad_s = six_dof ? Vec3(get3(ws, v.omega_air_body)) : Vec3::Zero();
  in.cg_body_m = get3(ws, v.cg_body);
  in.altitude_m = ws.scalar(v.altitude);
  return in;
}

/// The incidence rates (eq. 15) from the total translational acceleration and the wind's
/// change along the path (dynamics::incidence_rates), for the moment's incidence-rate terms.
template <typename Add>
void add_incidence_rates(const FlightModel& model, Add& add) {
  const FlightVariables& v = model.vars();
  const double omega_e = model.mission().environment.rotation_rate_rad_s;
  add("incidence_rates",
      {v.r_eci, v.v_eci, v.v_ned, v.altitude, v.wind_ned, v.dcm_ned_from_eci, v.dcm_body_from_eci,
       v.omega_body, v.mass, v.gravity_eci, v.thrust_force_body, v.aero_force_body,
       v.control_force_body, v.jet_force_body},
      {v.wind_rate_ned, v.incidence_rates},
      [v, omega_e, wind = model.mission().environment.wind](double t, Workspace& ws) {
        const double climb_m_s = -get3(ws, v.v_ned).z();
        const Vec3 wind_rate =
            wind ? wind->rate_ned_m_s2(ws.scalar(v.altitude), climb_m_s, t) : Vec3::Zero();
        dynamics::IncidenceRateInput in;
        in.dcm_body_from_eci = get33(ws, v.dcm_body_from_eci);
        in.dcm_ned_from_eci = get33(ws, v.dcm_ned_from_eci);
        in.r_eci_m = get3(ws, v.r_eci);
        in.v_eci_m_s = get3(ws, v.v_eci);
        in.accel_eci_m_s2 = dynamics::translational_acceleration_eci(
            in.dcm_body_from_eci.transpose(), non_gravitational_force_body(v, ws, true),
            ws.scalar(v.mass), get3(ws, v.gravity_eci));
        in.omega_body_rad_s = get3(ws, v.omega_body);
        in.wind_ned_m_s = get3(ws, v.wind_ned);
        in.wind_rate_ned_m_s2 = wind_rate;
        in.earth_rate_rad_s = omega_e;
        const dynamics::IncidenceRates r = dynamics::incidence_rates(in);
        put3(ws, v.wind_rate_ned) = wind_rate;
        put3(ws, v.incidence_rates) =
            Vec3(r.alpha_p_dot_rad_s, r.alpha_y_dot_rad_s, r.beta_dot_rad_s);
      });
}

/// The aerodynamic blocks of a phase. A model whose moment depends on the incidence rates
/// (eq. 15; AeroModel::uses_incidence_rates) is flown in 6-DOF as three blocks, so that the
/// rates come from the acceleration the force causes without an algebraic loop: the force and
/// the rate-free moment with its sensitivities, then the incidence rates from the total
/// acceleration (dynamics::incidence_rates), then the moment. Otherwise one block writes both.
template <typename Add>
void add_aerodynamics(const FlightModel& model, const PhaseConfig& phase, Add& add) {
  const FlightVariables& v = model.vars();
  const bool six = model.six_dof();
  const auto aero = phase.aero;
  const bool with_rates = six && aero && aero->uses_incidence_rates();
  const VarId moment_out = with_rates ? v.aero_moment_rate_free_body : v.aero_moment_body;
  auto evaluate = [v, aero, six, with_rates, moment_out](double, Workspace& ws) {
    if (!aero) {
      put3(ws, v.aero_force_body) = Vec3::Zero();
      put3(ws, moment_out) = Vec3::Zero();
      return;
    }
    const vehicle::AeroOutput out = aero->evaluate(aero_input(v, ws, six));
    put3(ws, v.aero_force_body) = out.force_body_N;
    put3(ws, moment_out) = out.moment_cg_body_Nm;
    if (with_rates) {
      MapM3 per_rate = put33(ws, v.aero_moment_per_rate);
      per_rate.col(0) = out.moment_per_alpha_dot_Nm_s;
      per_rate.col(1) = out.moment_per_alpha_y_dot_Nm_s;
      per_rate.col(2) = out.moment_per_beta_dot_Nm_s;
    }
  };
  if (!six) {
    add("aerodynamics",
        {v.mach, v.alpha, v.beta, v.alpha_p, v.alpha_y, v.alpha_total, v.qbar, v.airspeed,
         v.cg_body, v.altitude},
        {v.aero_force_body, v.aero_moment_body}, evaluate);
    return;
  }
  const std::initializer_list<VarId> reads{v.mach,    v.alpha,       v.beta,
                                           v.alpha_p, v.alpha_y,     v.alpha_total,
                                           v.qbar,    v.airspeed,    v.omega_air_body,
                                           v.cg_body, v.altitude};
  if (!with_rates) {
    add("aerodynamics", reads, {v.aero_force_body, v.aero_moment_body}, evaluate);
    return;
  }
  add("aerodynamics", reads,
      {v.aero_force_body, v.aero_moment_rate_free_body, v.aero_moment_per_rate}, evaluate);
  add_incidence_rates(model, add);
  add("aero_moment", {v.aero_moment_rate_free_body, v.aero_moment_per_rate, v.incidence_rates},
      {v.aero_moment_body}, [v](double, Workspace& ws) {
        put3(ws, v.aero_moment_body) = get3(ws, v.aero_moment_rate_free_body) +
                                       get33(ws, v.aero_moment_per_rate) *
                                           get3(ws, v.incidence_rates);
      });
}

}  // namespace

// ---------------------------------------------------------------------------------------------

FlightModel::FlightModel(std::shared_ptr<const MissionConfig> mission)
    : mission_(std::move(mission)) {
  if (!mission_) throw InputError("mission", "no mission");
  if (!mission_->vehicle) throw InputError("vehicle", "the mission has no vehicle");
  if (!mission_->environment.gravity) throw InputError("environment.gravity", "missing");
  const bool six = mission_->simulation.dof == Dof::six;
  const int tanks = static_cast<int>(mission_->vehicle->tank_count());
  vars_ = declare(registry_, six, tanks);
  layout_.tanks = std::max(tanks, 1);
  if (six) {
    layout_.q = 6;
    layout_.omega = 10;
    layout_.propellant = 13;
  }
  layout_.size = layout_.propellant + layout_.tanks;
  if (six) {
    layout_.gimbal = layout_.size;
    layout_.size += 2;
  }
  initially_known_ = {vars_.t_phase, vars_.r_eci, vars_.v_eci, vars_.propellant};
  if (six) {
    initially_known_.push_back(vars_.q_body_from_eci);
    initially_known_.push_back(vars_.omega_body);
    initially_known_.push_back(vars_.gimbal);
  }
  const auto& site = mission_->launch.site;
  dcm_launch_i_from_eci_ = math::dcm_ned_from_ecef(site.lat_rad, site.lon_rad) *
                           math::dcm_ecef_from_eci(rotation_angle_rad(0.0));
}

double FlightModel::rotation_angle_rad(double t_s) const {
  const auto& e = mission_->environment;
  return math::earth_rotation_angle_rad(t_s, e.rotation_rate_rad_s, e.rotation_angle_at_epoch_rad);
}

// ---------------------------------------------------------------------------------------------

PhaseComputation::PhaseComputation(const FlightModel& model, const PhaseConfig& phase,
                                   const DiscreteState& discrete)
    : discrete_(&discrete) {
  const MissionConfig& m = model.mission();
  const FlightVariables& v = model.vars();
  const bool six = model.six_dof();
  const EnvironmentConfig& env = m.environment;
  const double omega_e = env.rotation_rate_rad_s;
  const vehicle::Vehicle& veh = *m.vehicle;
  const DiscreteState* ds = &discrete;
  const FlightModel* fm = &model;
  auto add = [&](std::string name, std::initializer_list<VarId> reads,
                 std::initializer_list<VarId> writes, FunctionBlock::Function fn) {
    blocks_.push_back(
        std::make_unique<FunctionBlock>(std::move(name), reads, writes, std::move(fn)));
  };

  add("earth_position", {v.r_eci, v.v_eci},
      {v.r_ecef, v.v_ecef, v.latitude, v.longitude, v.altitude, v.dcm_ned_from_eci, v.v_ned},
      [v, fm, omega_e, shape = env.shape](double t, Workspace& ws) {
        const Mat3 c_ecef_eci = math::dcm_ecef_from_eci(fm->rotation_angle_rad(t));
        const Vec3 r = get3(ws, v.r_eci);
        const Vec3 r_ecef = c_ecef_eci * r;
        const Vec3 v_ecef =
            c_ecef_eci * dynamics::earth_relative_velocity_eci(r, get3(ws, v.v_eci), omega_e);
        const math::Geodetic g = math::geodetic_from_ecef(r_ecef, shape);
        const Mat3 c_ned_ecef = math::dcm_ned_from_ecef(g.lat_rad, g.lon_rad);
        put3(ws, v.r_ecef) = r_ecef;
        put3(ws, v.v_ecef) = v_ecef;
        ws.scalar(v.latitude) = g.lat_rad;
        ws.scalar(v.longitude) = g.lon_rad;
        ws.scalar(v.altitude) = g.alt_m;
        put33(ws, v.dcm_ned_from_eci) = c_ned_ecef * c_ecef_eci;
        put3(ws, v.v_ned) = c_ned_ecef * v_ecef;
      });

  add("atmosphere", {v.altitude}, {v.temperature, v.pressure, v.density, v.speed_of_sound},
      [v, atm = env.atmosphere](double, Workspace& ws) {
        if (!atm) {
          ws.scalar(v.temperature) = k_nan;
          ws.scalar(v.pressure) = 0.0;
          ws.scalar(v.density) = 0.0;
          ws.scalar(v.speed_of_sound) = k_nan;
          return;
        }
        const env::AtmosphereSample s = atm->at(ws.scalar(v.altitude));
        ws.scalar(v.temperature) = s.temperature_k;
        ws.scalar(v.pressure) = s.pressure_pa;
        ws.scalar(v.density) = s.density_kg_m3;
        ws.scalar(v.speed_of_sound) = speed_of_sound_or_ideal_gas(s);
      });

  add("wind", {v.altitude}, {v.wind_ned}, [v, wind = env.wind](double t, Workspace& ws) {
    put3(ws, v.wind_ned) = wind ? wind->velocity_ned_m_s(ws.scalar(v.altitude), t) : Vec3::Zero();
  });

  add("air_data", {v.v_ned, v.wind_ned, v.density, v.speed_of_sound},
      {v.v_air_ned, v.airspeed, v.mach, v.qbar}, [v](double, Workspace& ws) {
        const dynamics::AirData a =
            dynamics::air_data(get3(ws, v.v_ned), get3(ws, v.wind_ned), ws.scalar(v.density),
                               ws.scalar(v.speed_of_sound));
        put3(ws, v.v_air_ned) = a.v_air_ned_m_s;
        ws.scalar(v.airspeed) = a.airspeed_m_s;
        ws.scalar(v.mach) = a.mach;  // NaN where the speed of sound is undefined (vacuum)
        ws.scalar(v.qbar) = a.qbar_pa;
      });

  // Guidance: in 3-DOF the command is the attitude; in 6-DOF it feeds the control law.
  const auto steering = phase.steering;
  if (!six && !steering) {
    throw InputError("phases." + phase.name + ".guidance",
                     "a 3-DOF run needs a guidance law in every phase (the attitude follows it)");
  }
  auto guidance_input = [v, fm, ds, omega_e](double t, const Workspace& ws, bool six_dof) {
    guidance::GuidanceInput in;
    in.t_s = t;
    in.t_phase_s = ws.scalar(v.t_phase);
    in.dcm_ned_from_eci = get33(ws, v.dcm_ned_from_eci);
    in.dcm_launch_i_from_eci = fm->dcm_launch_i_from_eci();
    in.r_eci_m = get3(ws, v.r_eci);
    in.v_eci_m_s = get3(ws, v.v_eci);
    in.v_rel_ned_m_s = get3(ws, v.v_air_ned);
    in.dcm_body_from_eci_at_phase_start = ds->dcm_body_from_eci_at_phase_start();
    in.earth_rate_rad_s = omega_e;
    if (six_dof) {
      in.dcm_body_from_eci = get33(ws, v.dcm_body_from_eci);
      in.omega_body_rad_s = get3(ws, v.omega_body);
      in.gravity_eci_m_s2 = get3(ws, v.gravity_eci);
    } else {
      in.dcm_body_from_eci = ds->dcm_body_from_eci_at_phase_start();
    }
    return in;
  };

  if (six) {
    add("attitude", {v.q_body_from_eci}, {v.dcm_body_from_eci}, [v](double, Workspace& ws) {
      const auto q = ws.view(v.q_body_from_eci);
      put33(ws, v.dcm_body_from_eci) =
          math::dcm_from_quat(Quat(q[0], q[1], q[2], q[3]).normalized());
    });
    add("air_relative_rates", {v.omega_body, v.dcm_body_from_eci}, {v.omega_air_body},
        [v, omega_e](double, Workspace& ws) {
          // eq. 2-3: the atmosphere turns with the earth.
          put3(ws, v.omega_air_body) =
              get3(ws, v.omega_body) - get33(ws, v.dcm_body_from_eci) * Vec3(0, 0, omega_e);
        });
    add("guidance",
        {v.t_phase, v.dcm_ned_from_eci, v.r_eci, v.v_eci, v.v_air_ned, v.dcm_body_from_eci,
         v.omega_body, v.gravity_eci},
        {v.cmd_dcm_body_from_eci, v.cmd_omega_body},
        [v, steering, guidance_input](double t, Workspace& ws) {
          if (!steering) {
            put33(ws, v.cmd_dcm_body_from_eci) = get33(ws, v.dcm_body_from_eci);
            put3(ws, v.cmd_omega_body) = get3(ws, v.omega_body);
            return;
          }
          const guidance::AttitudeCommand c = steering->command(guidance_input(t, ws, true));
          put33(ws, v.cmd_dcm_body_from_eci) = c.dcm_body_from_eci;
          put3(ws, v.cmd_omega_body) = c.omega_body_rad_s;
        });
  } else {
    add("guidance", {v.t_phase, v.dcm_ned_from_eci, v.r_eci, v.v_eci, v.v_air_ned},
        {v.dcm_body_from_eci}, [v, steering, guidance_input](double t, Workspace& ws) {
          const guidance::AttitudeCommand c = steering->command(guidance_input(t, ws, false));
          put33(ws, v.dcm_body_from_eci) = c.dcm_body_from_eci;
        });
  }

  add("incidence", {v.dcm_body_from_eci, v.dcm_ned_from_eci, v.v_air_ned},
      {v.v_air_body, v.alpha, v.beta, v.alpha_p, v.alpha_y, v.alpha_total},
      [v](double, Workspace& ws) {
        const Vec3 v_air_body = get33(ws, v.dcm_body_from_eci) *
                                get33(ws, v.dcm_ned_from_eci).transpose() * get3(ws, v.v_air_ned);
        const dynamics::Incidence inc = dynamics::incidence(v_air_body);
        put3(ws, v.v_air_body) = v_air_body;
        ws.scalar(v.alpha) = inc.alpha_rad;
        ws.scalar(v.beta) = inc.beta_rad;
        ws.scalar(v.alpha_p) = inc.alpha_p_rad;
        ws.scalar(v.alpha_y) = inc.alpha_y_rad;
        ws.scalar(v.alpha_total) = inc.alpha_total_rad;
      });

  // Parts are jettisoned only at phase transitions: the phase's attached configuration is
  // fixed, and its mass model precomputed (vehicle::AttachedMassModel).
  mass_model_ = std::make_unique<vehicle::AttachedMassModel>(veh, discrete.attached());
  const vehicle::AttachedMassModel* mass_model = mass_model_.get();
  add("mass_properties", {v.propellant}, {v.mass, v.cg_body, v.inertia_body},
      [v, &veh, mass_model](double, Workspace& ws) {
        const auto prop = ws.view(v.propellant).first(veh.tank_count());
        const vehicle::MassProperties mp = mass_model->mass_properties(prop);
        ws.scalar(v.mass) = mp.mass_kg;
        put3(ws, v.cg_body) = mp.cg_body_m;
        put33(ws, v.inertia_body) = mp.inertia_cg_body_kg_m2;
      });

  add("propulsion", {v.propellant, v.pressure, v.cg_body},
      {v.thrust_force_body, v.thrust_moment_body, v.thrust, v.mass_flow, v.jet_exit_body,
       v.propellant_rate},
      [v, &veh, ds](double t, Workspace& ws) {
        const auto prop = ws.view(v.propellant);
        auto rate = ws.view(v.propellant_rate);
        std::fill(rate.begin(), rate.end(), 0.0);
        const Vec3 cg = get3(ws, v.cg_body);
        const double p_amb = ws.scalar(v.pressure);
        Vec3 force = Vec3::Zero();
        Vec3 moment = Vec3::Zero();
        Vec3 flow_weighted_exit = Vec3::Zero();
        double thrust = 0.0;
        double flow = 0.0;
        for (std::size_t i = 0; i < veh.motor_count(); ++i) {
          const double t_ign = ds->ignition_time_s(i);
          if (std::isnan(t_ign) || ds->cut_off(i) || !ds->attached().stage(veh.motor_stage(i))) {
            continue;
          }
          const std::size_t tank = veh.motor_tank(i);
          // Depletion is an event of the run (located, then the motor is cut off), so within
          // a step the motor burns on as if a trace of propellant were left: no step sees the
          // thrust vanish part-way.
          const double left = std::max(prop[tank], std::numeric_limits<double>::min());
          const vehicle::MotorOutput out = veh.motor(i).evaluate(
              time_since_ignition_s(veh.motor(i), t, t_ign), std::isfinite(p_amb) ? p_amb : 0.0,
              left);
          if (out.burned_out) continue;
          const Vec3 f = out.thrust_N * out.direction_body;
          force += f;
          moment += (out.thrust_point_body_m - cg).cross(f);  // eq. 26, M_T
          thrust += out.thrust_N;
          flow += out.mass_flow_kg_s;
          flow_weighted_exit += out.mass_flow_kg_s * out.thrust_point_body_m;
          rate[tank] += out.mass_flow_kg_s;
        }
        put3(ws, v.thrust_force_body) = force;
        put3(ws, v.thrust_moment_body) = moment;
        ws.scalar(v.thrust) = thrust;
        ws.scalar(v.mass_flow) = flow;
        put3(ws, v.jet_exit_body) = flow > 0 ? Vec3(flow_weighted_exit / flow) : cg;
      });

  add_aerodynamics(model, phase, add);
  add("gravity", {v.r_eci}, {v.gravity_eci}, [v, grav = env.gravity](double, Workspace& ws) {
    // Zonal models are axisymmetric about the spin axis: evaluating them in ECI is exact.
    put3(ws, v.gravity_eci) = grav->acceleration(get3(ws, v.r_eci));
  });

  if (six) {
    add("mass_rate", {v.propellant, v.propellant_rate, v.mass, v.cg_body}, {v.inertia_rate_body},
        [v, &veh, mass_model](double, Workspace& ws) {
          const std::size_t n = veh.tank_count();
          const auto prop = ws.view(v.propellant).first(n);
          auto rate = ws.view(v.propellant_rate).first(n);
          std::array<double, vehicle::AttachedSet::k_max_parts> dprop{};
          for (std::size_t i = 0; i < n; ++i) dprop[i] = -rate[i];
          // The mass_properties block has the total mass and cg of this evaluation.
          const vehicle::MassPropertiesRate r =
              mass_model->rate(prop, std::span<const double>(dprop.data(), n), ws.scalar(v.mass),
                               get3(ws, v.cg_body));
          put33(ws, v.inertia_rate_body) = r.inertia_rate_body_kg_m2_s;
        });
    const auto control = phase.control;
    // The gimbal actuator is a first-order lag of time constant tau with the control law's
    // rate limit: the law is asked for the angles it would reach from the current ones (the
    // state) within tau, and the actuator rate is their difference over tau. Laws without a
    // gimbal command zero angles, so the actuator relaxes to neutral.
    const double tau = m.simulation.actuator_time_constant_s;
    add("control",
        {v.cmd_dcm_body_from_eci, v.cmd_omega_body, v.dcm_body_from_eci, v.omega_body,
         v.inertia_body, v.thrust, v.jet_exit_body, v.cg_body, v.qbar, v.gimbal},
        {v.control_force_body, v.control_moment_body, v.d_gimbal},
        [v, control, tau](double, Workspace& ws) {
          const auto gimbal = ws.view(v.gimbal);
          auto d_gimbal = ws.view(v.d_gimbal);
          if (!control) {
            put3(ws, v.control_force_body) = Vec3::Zero();
            put3(ws, v.control_moment_body) = Vec3::Zero();
            d_gimbal[0] = -gimbal[0] / tau;
            d_gimbal[1] = -gimbal[1] / tau;
            return;
          }
          guidance::ControlInput in;
          in.cmd.dcm_body_from_eci = get33(ws, v.cmd_dcm_body_from_eci);
          in.cmd.omega_body_rad_s = get3(ws, v.cmd_omega_body);
          in.dcm_body_from_eci = get33(ws, v.dcm_body_from_eci);
          in.omega_body_rad_s = get3(ws, v.omega_body);
          in.inertia_body_kg_m2 = get33(ws, v.inertia_body);
          in.thrust_N = ws.scalar(v.thrust);
          in.thrust_point_from_cg_body_m = get3(ws, v.jet_exit_body) - get3(ws, v.cg_body);
          in.qbar_pa = ws.scalar(v.qbar);
          in.gimbal_pitch_prev_rad = gimbal[0];
          in.gimbal_yaw_prev_rad = gimbal[1];
          in.dt_s = tau;
          const guidance::ControlOutput out = control->control(in);
          put3(ws, v.control_force_body) = out.force_body_N;
          put3(ws, v.control_moment_body) = out.moment_body_Nm;
          d_gimbal[0] = (out.gimbal_pitch_rad - gimbal[0]) / tau;
          d_gimbal[1] = (out.gimbal_yaw_rad - gimbal[1]) / tau;
        });
    const bool jet = phase.jet_damping;
    add("jet_damping", {v.mass_flow, v.jet_exit_body, v.cg_body, v.omega_body},
        {v.jet_force_body, v.jet_moment_body}, [v, jet](double, Workspace& ws) {
          const double mdot = jet ? ws.scalar(v.mass_flow) : 0.0;
          const Vec3 r_exit = get3(ws, v.jet_exit_body) - get3(ws, v.cg_body);
          const Vec3 omega = get3(ws, v.omega_body);
          put3(ws, v.jet_force_body) = dynamics::jet_damping_force(mdot, r_exit, omega);
          put3(ws, v.jet_moment_body) = dynamics::jet_damping_moment(mdot, r_exit, omega);
        });
    add("equations_of_motion",
        {v.v_eci, v.q_body_from_eci, v.omega_body, v.dcm_body_from_eci, v.mass, v.inertia_body,
         v.inertia_rate_body, v.thrust_force_body, v.thrust_moment_body, v.aero_force_body,
         v.aero_moment_body, v.control_force_body, v.control_moment_body, v.jet_force_body,
         v.jet_moment_body, v.gravity_eci, v.propellant_rate},
        {v.d_r, v.d_v, v.d_q, v.d_omega, v.d_propellant},
        [v, inertia_rate_term = m.simulation.inertia_rate_term](double, Workspace& ws) {
          const Vec3 force = non_gravitational_force_body(v, ws, true);
          const Vec3 moment = get3(ws, v.thrust_moment_body) + get3(ws, v.aero_moment_body) +
                              get3(ws, v.control_moment_body) + get3(ws, v.jet_moment_body);
          const Mat3 c_body_eci = get33(ws, v.dcm_body_from_eci);
          put3(ws, v.d_r) = get3(ws, v.v_eci);
          put3(ws, v.d_v) = dynamics::translational_acceleration_eci(
              c_body_eci.transpose(), force, ws.scalar(v.mass), get3(ws, v.gravity_eci));
          const Vec3 omega = get3(ws, v.omega_body);
          // simulation.inertia_rate_term: without it, I w' = M - w x (I w).
          const Mat3 inertia_rate =
              inertia_rate_term ? Mat3(get33(ws, v.inertia_rate_body)) : Mat3::Zero();
          put3(ws, v.d_omega) = dynamics::angular_acceleration_body(get33(ws, v.inertia_body),
                                                                    inertia_rate, omega, moment);
          const auto qv = ws.view(v.q_body_from_eci);
          const Quat dq = math::quat_derivative(Quat(qv[0], qv[1], qv[2], qv[3]), omega);
          auto out = ws.view(v.d_q);
          out[0] = dq.w();
          out[1] = dq.x();
          out[2] = dq.y();
          out[3] = dq.z();
          const auto rate = ws.view(v.propellant_rate);
          auto dp = ws.view(v.d_propellant);
          for (std::size_t i = 0; i < dp.size(); ++i) dp[i] = -rate[i];
        });
  } else {
    add("equations_of_motion",
        {v.v_eci, v.dcm_body_from_eci, v.mass, v.thrust_force_body, v.aero_force_body,
         v.gravity_eci, v.propellant_rate},
        {v.d_r, v.d_v, v.d_propellant}, [v](double, Workspace& ws) {
          const Vec3 force = non_gravitational_force_body(v, ws, false);
          put3(ws, v.d_r) = get3(ws, v.v_eci);
          put3(ws, v.d_v) = dynamics::translational_acceleration_eci(
              get33(ws, v.dcm_body_from_eci).transpose(), force, ws.scalar(v.mass),
              get3(ws, v.gravity_eci));
          const auto rate = ws.view(v.propellant_rate);
          auto dp = ws.view(v.d_propellant);
          for (std::size_t i = 0; i < dp.size(); ++i) dp[i] = -rate[i];
        });
  }

  std::vector<const Block*> ptrs;
  for (const auto& b : blocks_) ptrs.push_back(b.get());
  sequence_ = std::make_unique<Sequence>(ptrs, model.registry(), model.initially_known());
}

PhaseComputation::~PhaseComputation() = default;

// ---------------------------------------------------------------------------------------------

FlightSystem::FlightSystem(const FlightModel& model)
    : model_(model),
      ws_(model.registry()),
      // The derivatives are the last variables declared: one contiguous range (declare()).
      derivatives_offset_(model.registry().offset(model.vars().d_r)),
      memo_x_(VecX::Zero(model.layout().size)) {}

void FlightSystem::set_phase(const PhaseComputation* phase, double phase_start_s) {
  phase_ = phase;
  phase_start_s_ = phase_start_s;
  memo_valid_ = false;
}

void FlightSystem::load(double t, const VecX& x) {
  const StateLayout& l = model_.layout();
  const FlightVariables& v = model_.vars();
  ws_.scalar(v.t_phase) = t - phase_start_s_;
  auto copy = [&](VarId id, int offset) {
    auto dst = ws_.view(id);
    for (std::size_t i = 0; i < dst.size(); ++i) dst[i] = x[offset + static_cast<int>(i)];
  };
  copy(v.r_eci, l.r);
  copy(v.v_eci, l.v);
  if (model_.six_dof()) {
    copy(v.q_body_from_eci, l.q);
    copy(v.omega_body, l.omega);
    copy(v.gimbal, l.gimbal);
  }
  copy(v.propellant, l.propellant);
}

void FlightSystem::evaluate(double t, const VecX& x) {
  if (!phase_) throw NumericalError("flight system evaluated before a phase was set");
  if (x.size() != memo_x_.size()) {
    throw InputError("x", "expected a state of " + std::to_string(memo_x_.size()) +
                              " components, got " + std::to_string(x.size()));
  }
  const std::uint64_t version = phase_->discrete().version();
  if (memo_valid_ && t == memo_t_s_ && version == memo_version_ && x == memo_x_) return;
  memo_valid_ = false;  // stays so if the sequence throws part-way
  load(t, x);
  phase_->sequence().run(t, ws_);
  const std::span<const double> values = ws_.values();
  for (std::size_t i = derivatives_offset_; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) [[unlikely]] {
      check_finite(t);
      throw NumericalError(fmt::format("non-finite derivative at t = {} s", t));
    }
  }
  memo_t_s_ = t;
  memo_version_ = version;
  memo_x_ = x;  // same size: no allocation
  memo_valid_ = true;
}

void FlightSystem::check_finite(double t_s) const {
  if (!phase_) return;
  const VariableRegistry& reg = model_.registry();
  for (const Block* block : phase_->sequence().blocks()) {
    for (VarId id : block->writes()) {
      if (reg.may_be_undefined(id)) continue;
      const auto values = ws_.view(id);
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (std::isfinite(values[i])) continue;
        throw NumericalError(fmt::format(
            "non-finite value {} in flight variable '{}'{} written by block '{}' at t = {} s",
            values[i], reg.name(id), values.size() > 1 ? fmt::format("[{}]", i) : "",
            block->name(), t_s));
      }
    }
  }
}

void FlightSystem::derivatives(double t, const VecX& x, VecX& dxdt) {
  evaluate(t, x);
  const StateLayout& l = model_.layout();
  const FlightVariables& v = model_.vars();
  auto store = [&](VarId id, int offset) {
    const auto src = ws_.view(id);
    for (std::size_t i = 0; i < src.size(); ++i) dxdt[offset + static_cast<int>(i)] = src[i];
  };
  store(v.d_r, l.r);
  store(v.d_v, l.v);
  if (model_.six_dof()) {
    store(v.d_q, l.q);
    store(v.d_omega, l.omega);
    store(v.d_gimbal, l.gimbal);
  }
  store(v.d_propellant, l.propellant);
}

// ---------------------------------------------------------------------------------------------

VecX initial_state(const FlightModel& model) {
  const MissionConfig& m = model.mission();
  const InitialStateConfig& ic = m.initial;
  const StateLayout& l = model.layout();
  const double omega_e = m.environment.rotation_rate_rad_s;
  const Mat3 c_ecef_eci = math::dcm_ecef_from_eci(model.rotation_angle_rad(0.0));
  const Vec3 r_ecef = math::ecef_from_geodetic(ic.position, m.environment.shape);
  const Mat3 c_ned_ecef = math::dcm_ned_from_ecef(ic.position.lat_rad, ic.position.lon_rad);
  const Mat3 c_body_ned =
      math::dcm_from_euler321(ic.euler_ned_rad[0], ic.euler_ned_rad[1], ic.euler_ned_rad[2]);
  const Mat3 c_body_eci = c_body_ned * c_ned_ecef * c_ecef_eci;
  const Vec3 v_rel_ecef = c_ned_ecef.transpose() *
                          (ic.velocity_ned_m_s + c_body_ned.transpose() * ic.velocity_body_m_s);
  const math::PosVel eci =
      math::eci_from_ecef(math::PosVel{r_ecef, v_rel_ecef}, model.rotation_angle_rad(0.0), omega_e);
  VecX x = VecX::Zero(l.size);
  x.segment<3>(l.r) = eci.r_m;
  x.segment<3>(l.v) = eci.v_m_s;
  if (model.six_dof()) {
    const Quat q = math::quat_from_dcm(c_body_eci);
    x.segment<4>(l.q) << q.w(), q.x(), q.y(), q.z();
    Vec3 omega = ic.omega_body_rad_s;
    if (ic.omega_relative_to_earth) omega += c_body_eci * Vec3(0, 0, omega_e);
    x.segment<3>(l.omega) = omega;
  }
  const auto capacity = m.vehicle->tank_capacity_kg();
  for (std::size_t i = 0; i < capacity.size(); ++i)
    x[l.propellant + static_cast<int>(i)] = capacity[i];
  return x;
}

}  // namespace simspace::sim

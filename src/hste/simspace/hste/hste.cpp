#include "simspace/hste/hste.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/ode/integrate.hpp"
#include "simspace/ode/stepper.hpp"
#include "simspace/ode/system.hpp"

namespace simspace::hste {
namespace {

constexpr double k_half_pi = constants::k_pi / 2.0;
constexpr double k_p_sl_pa = constants::us76::k_p0_pa;  // p_sl of the Isp law
constexpr int k_dim = 5;                                // [V, gamma, h, s, m]

enum class Phase { vertical, pitch_over, gravity_turn, steering };

std::string stage_key(std::size_t i, const char* field) {
  return "stages[" + std::to_string(i) + "]." + field;
}

void require(bool ok, const std::string& key, const std::string& expected) {
  if (!ok) throw InputError(key, "expected " + expected);
}

/// The HSTE right-hand side (header) for one phase and one burning stage.
class HsteSystem final : public ode::System {
 public:
  HsteSystem(const HsteEarth& earth, const env::Atmosphere* atmosphere)
      : earth_(earth), atmosphere_(atmosphere) {}

  /// Switches phase and stage; `steer_t0_s`, tan_a and b only matter when steering.
  void set(Phase phase, const HsteStage& stage, double pitch_over_alpha_rad, double steer_t0_s,
           double tan_a, double b_per_s) {
    phase_ = phase;
    stage_ = &stage;
    kick_rad_ = pitch_over_alpha_rad;
    steer_t0_s_ = steer_t0_s;
    tan_a_ = tan_a;
    b_per_s_ = b_per_s;
  }

  int dimension() const override { return k_dim; }

  /// Forces and environment at (t, x) in the current phase and stage.
  HsteSample sample(double t, const VecX& x) const {
    HsteSample out;
    out.t_s = t;
    out.speed_m_s = x(0);
    out.flight_path_rad = x(1);
    out.altitude_m = x(2);
    out.downrange_m = x(3);
    out.mass_kg = x(4);
    const double v = x(0);
    const double h = x(2);
    const double r0 = earth_.radius_m;
    const double r = r0 + h;
    out.gravity_m_s2 = (earth_.flat || earth_.uniform_gravity)
                           ? earth_.g0_m_s2
                           : earth_.g0_m_s2 * (r0 / r) * (r0 / r);
    if (atmosphere_ != nullptr) {
      const env::AtmosphereSample air = atmosphere_->at(h);
      out.pressure_pa = air.pressure_pa;
      out.dynamic_pressure_pa = 0.5 * air.density_kg_m3 * v * v;
      if (air.density_kg_m3 > 0.0 && stage_->reference_area_m2 > 0.0) {
        out.drag_coefficient = drag_coefficient(v, air.speed_of_sound_m_s);
        out.drag_n = out.dynamic_pressure_pa * stage_->reference_area_m2 * out.drag_coefficient;
      }
    }
    const HsteStage& s = *stage_;
    const double isp_s = s.isp_vac_s - (s.isp_vac_s - s.isp_sl_s) * out.pressure_pa / k_p_sl_pa;
    out.thrust_n = s.mass_flow_kg_s * constants::k_g0_m_s2 * isp_s;
    out.alpha_rad = angle_of_attack(t, x(1), x(3));
    return out;
  }

  void derivatives(double t, const VecX& x, VecX& dxdt) override {
    const HsteSample f = sample(t, x);
    const double v = x(0);
    const double gamma = x(1);
    const double m = x(4);
    const double r = earth_.radius_m + x(2);
    const bool flat = earth_.flat;
    const double g = f.gravity_m_s2;
    const double cg = std::cos(gamma);
    dxdt(0) = (f.thrust_n * std::cos(f.alpha_rad) - f.drag_n) / m - g * std::sin(gamma);
    if (phase_ == Phase::vertical) {
      dxdt(1) = 0.0;  // gamma held at 90 deg; V may be 0 here
    } else {
      const double centripetal = flat ? 0.0 : v / r;
      dxdt(1) = f.thrust_n * std::sin(f.alpha_rad) / (m * v) + (centripetal - g / v) * cg;
    }
    dxdt(2) = v * std::sin(gamma);
    dxdt(3) = flat ? v * cg : v * cg * earth_.radius_m / r;
    dxdt(4) = -stage_->mass_flow_kg_s;
  }

 private:
  double drag_coefficient(double v, double sound_m_s) const {
    if (!stage_->drag_coefficient_vs_mach) return stage_->drag_coefficient;
    const interp::Table<1>& table = *stage_->drag_coefficient_vs_mach;
    const double mach =
        std::isfinite(sound_m_s) ? v / sound_m_s : table.axes()[0].breakpoints.back();
    return table(mach);
  }

  double angle_of_attack(double t, double gamma, double s_m) const {
    switch (phase_) {
      case Phase::vertical:
      case Phase::gravity_turn:
        return 0.0;
      case Phase::pitch_over:
        return -kick_rad_;
      case Phase::steering: {
        const double psi = std::atan(tan_a_ - b_per_s_ * (t - steer_t0_s_));
        const double phi = earth_.flat ? 0.0 : s_m / earth_.radius_m;
        return psi - (gamma - phi);
      }
    }
    return 0.0;
  }

  const HsteEarth& earth_;
  const env::Atmosphere* atmosphere_;
  Phase phase_ = Phase::vertical;
  const HsteStage* stage_ = nullptr;
  double kick_rad_ = 0.0;
  double steer_t0_s_ = 0.0;
  double tan_a_ = 0.0;
  double b_per_s_ = 0.0;
};

VecX to_vector(const HsteState& s) {
  VecX x(k_dim);
  x << s.speed_m_s, s.flight_path_rad, s.altitude_m, s.downrange_m, s.mass_kg;
  return x;
}

HsteState to_state(double t, const VecX& x) {
  return {t, x(0), x(1), x(2), x(3), x(4)};
}

/// One integrator run bound to one system, phase after phase.
class Flight {
 public:
  Flight(const HsteEarth& earth, const env::Atmosphere* atmosphere, const HsteIntegration& cfg)
      : sys_(earth, atmosphere), cfg_(cfg) {
    ode::StepperOptions opts;
    opts.step_s = cfg.first_step_s;
    opts.rel_tol = cfg.rel_tol;
    opts.abs_tol = cfg.abs_tol;
    stepper_ = ode::make_stepper(cfg.method, opts);
  }

  HsteSystem& system() { return sys_; }

  /// Samples of the current phase go to `out` (if not null) on the grid k * step_s, tagged
  /// with `stage`; set before each run.
  void sample_into(std::vector<HsteSample>* out, double step_s, int stage) {
    samples_ = out;
    sample_step_s_ = step_s;
    stage_ = stage;
  }

  /// Integrates from `state` to t_end, or to the burnout mass `m_burnout_kg` if finite (then
  /// the event must occur before t_end).
  HsteState run(const HsteState& state, double t_end, double m_burnout_kg) {
    stepper_->initialize(sys_, state.t_s, to_vector(state));
    ode::IntegrateOptions opts;
    opts.t_end = t_end;
    opts.event_time_tol_s = cfg_.event_time_tol_s;
    if (samples_ != nullptr) {
      record(state.t_s, to_vector(state));
      opts.output_interval_s = sample_step_s_;
      opts.output_origin_s = 0.0;
      opts.observer = [this](double t, const VecX& x) { record(t, x); };
    }
    std::array<ode::Event, 1> events{};
    std::span<const ode::Event> active{};
    if (std::isfinite(m_burnout_kg)) {
      events[0] = {"burnout", [m_burnout_kg](double, const VecX& x) { return x(4) - m_burnout_kg; },
                   ode::Direction::falling};
      active = events;
    }
    const ode::IntegrateResult r = ode::integrate(sys_, *stepper_, active, opts);
    if (!active.empty() && r.reason != ode::IntegrateResult::Reason::event) {
      throw NumericalError("hste: burnout not reached by t = " + std::to_string(t_end) + " s");
    }
    if (r.reason == ode::IntegrateResult::Reason::max_steps) {
      throw NumericalError("hste: step limit reached at t = " + std::to_string(r.t) + " s");
    }
    HsteState out = to_state(r.t, r.x);
    if (std::isfinite(m_burnout_kg)) out.mass_kg = m_burnout_kg;  // exact at the event
    return out;
  }

 private:
  void record(double t, const VecX& x) {
    HsteSample s = sys_.sample(t, x);
    s.stage = stage_;
    samples_->push_back(s);
  }

  HsteSystem sys_;
  HsteIntegration cfg_;
  std::unique_ptr<ode::Stepper> stepper_;
  std::vector<HsteSample>* samples_ = nullptr;
  double sample_step_s_ = 0.0;
  int stage_ = 0;
};

double burn_time_s(const HsteStage& s) {
  return s.propellant_kg / s.mass_flow_kg_s;
}

double stack_mass_kg(const HsteVehicle& v, std::size_t from) {
  double m = v.payload_kg;
  for (std::size_t i = from; i < v.stages.size(); ++i) {
    m += v.stages[i].propellant_kg + v.stages[i].structure_kg;
  }
  return m;
}

void check_vehicle(const HsteVehicle& v, const HsteEarth& earth) {
  require(v.stages.size() >= 2, "stages", "at least two stages (one before steering)");
  require(v.payload_kg > 0.0 && std::isfinite(v.payload_kg), "payload_kg", "a payload > 0 kg");
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    const HsteStage& s = v.stages[i];
    require(s.propellant_kg > 0.0 && std::isfinite(s.propellant_kg), stage_key(i, "propellant_kg"),
            "propellant > 0 kg");
    require(s.structure_kg >= 0.0 && std::isfinite(s.structure_kg), stage_key(i, "structure_kg"),
            "structure >= 0 kg");
    require(s.mass_flow_kg_s > 0.0 && std::isfinite(s.mass_flow_kg_s),
            stage_key(i, "mass_flow_kg_s"), "a mass flow > 0 kg/s");
    require(s.isp_vac_s > 0.0 && std::isfinite(s.isp_vac_s), stage_key(i, "isp_vac_s"),
            "a vacuum Isp > 0 s");
    require(s.isp_sl_s > 0.0 && s.isp_sl_s <= s.isp_vac_s, stage_key(i, "isp_sl_s"),
            "a sea-level Isp in (0, isp_vac_s]");
    require(s.reference_area_m2 >= 0.0 && std::isfinite(s.reference_area_m2),
            stage_key(i, "reference_area_m2"), "an area >= 0 m^2");
    require(s.drag_coefficient >= 0.0 && std::isfinite(s.drag_coefficient),
            stage_key(i, "drag_coefficient"), "a drag coefficient >= 0");
  }
  const HsteStage& s1 = v.stages[0];
  const double liftoff_thrust_n = s1.mass_flow_kg_s * constants::k_g0_m_s2 * s1.isp_sl_s;
  require(liftoff_thrust_n > stack_mass_kg(v, 0) * earth.g0_m_s2, stage_key(0, "mass_flow_kg_s"),
          "a sea-level lift-off thrust above the lift-off weight");
}

}  // namespace

HsteModel::HsteModel(HsteVehicle vehicle, HsteEarth earth, HsteProfile profile,
                     const env::Atmosphere* atmosphere, HsteIntegration integration)
    : vehicle_(std::move(vehicle)),
      earth_(earth),
      profile_(profile),
      atmosphere_(atmosphere),
      integration_(std::move(integration)) {
  require(earth_.radius_m > 0.0 && std::isfinite(earth_.radius_m), "earth.radius_m",
          "a radius > 0 m");
  require(earth_.g0_m_s2 > 0.0 && std::isfinite(earth_.g0_m_s2), "earth.g0_m_s2",
          "a surface gravity > 0 m/s^2");
  require(std::isfinite(earth_.omega_rad_s), "earth.omega_rad_s", "a finite rotation rate");
  check_vehicle(vehicle_, earth_);
  require(profile_.vertical_rise_s > 0.0 && std::isfinite(profile_.vertical_rise_s),
          "profile.vertical_rise_s", "a vertical rise > 0 s (the pitch-over needs V > 0)");
  require(profile_.pitch_over_s >= 0.0, "profile.pitch_over_s", "a pitch-over time >= 0 s");
  require(profile_.vertical_rise_s + profile_.pitch_over_s < burn_time_s(vehicle_.stages[0]),
          "profile.pitch_over_s", "the pitch-over to end before first-stage burnout");
  require(profile_.pitch_over_alpha_rad >= 0.0 && profile_.pitch_over_alpha_rad < k_half_pi / 2.0,
          "profile.pitch_over_alpha_rad", "a kick angle in [0, pi/4) rad");
  require(std::isfinite(profile_.inclination_rad), "profile.inclination_rad",
          "a finite inclination");
  require(integration_.rel_tol > 0.0 && integration_.abs_tol > 0.0 &&
              integration_.event_time_tol_s > 0.0 && integration_.first_step_s > 0.0,
          "integration", "positive tolerances and first step");
}

struct HsteModel::Sampler {
  double step_s = 0.0;
  std::vector<HsteSample> samples;
};

HsteState HsteModel::fly_first_stage() const {
  return fly_first_stage(nullptr);
}

HsteState HsteModel::fly_first_stage(Sampler* sampler) const {
  Flight flight(earth_, atmosphere_, integration_);
  if (sampler != nullptr) flight.sample_into(&sampler->samples, sampler->step_s, 0);
  HsteSystem& sys = flight.system();
  const HsteStage& s1 = vehicle_.stages[0];
  const double kick = profile_.pitch_over_alpha_rad;
  const double t_b = burn_time_s(s1);
  const double m0 = stack_mass_kg(vehicle_, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  HsteState x{0.0, 0.0, k_half_pi, 0.0, 0.0, m0};
  sys.set(Phase::vertical, s1, kick, 0.0, 0.0, 0.0);
  x = flight.run(x, profile_.vertical_rise_s, nan);
  if (profile_.pitch_over_s > 0.0) {
    sys.set(Phase::pitch_over, s1, kick, 0.0, 0.0, 0.0);
    x = flight.run(x, profile_.vertical_rise_s + profile_.pitch_over_s, nan);
  }
  sys.set(Phase::gravity_turn, s1, kick, 0.0, 0.0, 0.0);
  // The event ends the phase at t_b; the end time is only a safety margin.
  x = flight.run(x, 1.01 * t_b + 1.0, m0 - s1.propellant_kg);

  if (profile_.add_earth_rotation) {  // eq. 46
    const double vx = x.speed_m_s * std::cos(x.flight_path_rad) +
                      earth_.omega_rad_s * earth_.radius_m * std::cos(profile_.inclination_rad);
    const double vy = x.speed_m_s * std::sin(x.flight_path_rad);
    x.speed_m_s = std::hypot(vx, vy);
    x.flight_path_rad = std::atan2(vy, vx);
  }
  x.mass_kg -= s1.structure_kg;
  return x;
}

HsteFlight HsteModel::fly_upper_stages(
    const HsteState& start, const HsteControls& c,
    const std::function<void(const HsteState&)>& observer) const {
  return fly_upper_stages(start, c, observer, nullptr);
}

HsteFlight HsteModel::fly_upper_stages(const HsteState& start, const HsteControls& c,
                                       const std::function<void(const HsteState&)>& observer,
                                       Sampler* sampler) const {
  const std::size_t n = vehicle_.stages.size();
  const HsteStage& last = vehicle_.stages.back();
  const double pn = c.last_stage_propellant_fraction;
  require(pn > 0.0 && std::isfinite(pn), "last_stage_propellant_fraction", "P_n > 0");
  require(std::isfinite(c.tan_a) && std::isfinite(c.b_per_s), "controls", "finite A and B");

  Flight flight(earth_, atmosphere_, integration_);
  HsteSystem& sys = flight.system();
  HsteFlight out;
  out.steering_start = start;
  HsteState x = start;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto sample_stage = [&](std::size_t k) {
    if (sampler != nullptr) {
      flight.sample_into(&sampler->samples, sampler->step_s, static_cast<int>(k));
    }
  };
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const HsteStage& s = vehicle_.stages[k];
    sample_stage(k);
    sys.set(Phase::steering, s, 0.0, start.t_s, c.tan_a, c.b_per_s);
    x = flight.run(x, x.t_s + 1.01 * burn_time_s(s) + 1.0, x.mass_kg - s.propellant_kg);
    x.mass_kg -= s.structure_kg;
    out.upper_burnouts.push_back(x);
    if (observer) observer(x);
  }
  const double burned_kg = pn * last.propellant_kg;
  require(burned_kg < x.mass_kg - vehicle_.payload_kg, "last_stage_propellant_fraction",
          "P_n that leaves more than the payload on board");
  sample_stage(n - 1);
  sys.set(Phase::steering, last, 0.0, start.t_s, c.tan_a, c.b_per_s);
  x = flight.run(x, x.t_s + burned_kg / last.mass_flow_kg_s, nan);
  out.final = x;
  if (observer) observer(x);
  return out;
}

HsteFlight HsteModel::fly(const HsteControls& controls) const {
  return fly_upper_stages(fly_first_stage(), controls);
}

std::vector<HsteSample> HsteModel::fly_sampled(const HsteControls& controls,
                                               double sample_step_s) const {
  require(sample_step_s > 0.0 && std::isfinite(sample_step_s), "sample_step_s",
          "a sample step > 0 s");
  Sampler sampler{sample_step_s, {}};
  const HsteState start = fly_first_stage(&sampler);
  fly_upper_stages(start, controls, {}, &sampler);
  return std::move(sampler.samples);
}

// ---- Newton-Raphson -------------------------------------------------------------------------

namespace {

/// Burn time of the upper stages before the last one, and their ideal speed increment.
std::pair<double, double> intermediate_burns(const HsteVehicle& v) {
  double t_s = 0.0;
  double dv = 0.0;
  for (std::size_t k = 1; k + 1 < v.stages.size(); ++k) {
    const HsteStage& s = v.stages[k];
    const double m0 = stack_mass_kg(v, k);
    t_s += burn_time_s(s);
    dv += constants::k_g0_m_s2 * s.isp_vac_s * std::log(m0 / (m0 - s.propellant_kg));
  }
  return {t_s, dv};
}

using Vec3d = Eigen::Vector3d;

Vec3d to_x(const HsteControls& c) {
  return {c.last_stage_propellant_fraction, c.tan_a, c.b_per_s};
}

HsteControls to_controls(const Vec3d& x) {
  return {x(0), x(1), x(2)};
}

/// Flies the upper stages at x; false if the flight fails (the trial is then rejected).
bool try_flight(const HsteModel& model, const HsteState& start, const Vec3d& x, HsteFlight& out,
                int& count) {
  ++count;
  try {
    out = model.fly_upper_stages(start, to_controls(x));
    return true;
  } catch (const NumericalError&) {
  } catch (const InputError&) {
  } catch (const env::OutOfRange&) {
  }
  return false;
}

Vec3d errors(const HsteFlight& f, const HsteTarget& t) {
  return {f.final.speed_m_s - t.speed_m_s, f.final.altitude_m - t.altitude_m,
          f.final.flight_path_rad - t.flight_path_rad};
}

}  // namespace

HsteControls initial_controls(const HsteModel& model, const HsteState& start,
                              const HsteTarget& target) {
  const HsteVehicle& v = model.vehicle();
  const HsteStage& last = v.stages.back();
  const double r0 = model.earth().radius_m;
  const bool flat = model.earth().flat;
  const double phi_s = flat ? 0.0 : start.downrange_m / r0;
  const auto [t_mid_s, dv_mid] = intermediate_burns(v);

  const double m0_last = stack_mass_kg(v, v.stages.size() - 1);
  const double c_last = constants::k_g0_m_s2 * last.isp_vac_s;
  const double dv_last = std::max(0.0, target.speed_m_s - start.speed_m_s - dv_mid);
  double pn = m0_last * (1.0 - std::exp(-dv_last / c_last)) / last.propellant_kg;
  pn = std::clamp(pn, 0.05, 1.5);
  const double t_go = t_mid_s + pn * last.propellant_kg / last.mass_flow_kg_s;

  const double a = std::tan(start.flight_path_rad - phi_s);
  const double phi_f = flat ? 0.0 : phi_s + 0.5 * (start.speed_m_s + target.speed_m_s) * t_go / r0;
  const double b = (a - std::tan(-phi_f)) / t_go;
  return {pn, a, b};
}

namespace {

HsteNewtonResult solve_from(const HsteModel& model, const HsteState& start,
                            const HsteTarget& target, const HsteControls& x0,
                            const HsteNewtonOptions& o) {
  require(o.max_iterations >= 1, "newton.max_iterations", ">= 1");
  require(o.speed_scale_m_s > 0.0 && o.altitude_scale_m > 0.0 && o.flight_path_scale_rad > 0.0,
          "newton.scales", "residual scales > 0");
  require(o.fd_relative_step > 0.0 && o.fd_relative_step < 0.1, "newton.fd_relative_step",
          "a relative step in (0, 0.1)");
  const Vec3d scale(o.speed_scale_m_s, o.altitude_scale_m, o.flight_path_scale_rad);
  const auto merit = [&](const Vec3d& e) { return e.cwiseQuotient(scale).norm(); };
  const auto done = [&](const Vec3d& e) {
    return std::abs(e(0)) <= o.speed_tol_m_s && std::abs(e(1)) <= o.altitude_tol_m &&
           std::abs(e(2)) <= o.flight_path_tol_rad;
  };

  HsteNewtonResult res;
  Vec3d x = to_x(x0);
  HsteFlight flight;
  if (!try_flight(model, start, x, flight, res.trajectories)) {
    res.message = "the flight at the first guess failed";
    res.controls = x0;
    return res;
  }
  const HsteStage& last = model.vehicle().stages.back();
  const double burn_s = last.propellant_kg / last.mass_flow_kg_s;
  const Vec3d typical(1.0, 1.0, 1.0 / burn_s);

  Vec3d e = errors(flight, target);
  double phi = merit(e);
  for (;;) {
    HsteNewtonIteration it{to_controls(x), e(0), e(1), e(2), phi, 0.0};
    if (done(e)) {
      res.history.push_back(it);
      res.converged = true;
      break;
    }
    if (res.iterations >= o.max_iterations) {
      res.history.push_back(it);
      res.message = "no convergence in " + std::to_string(o.max_iterations) + " Newton steps";
      break;
    }
    // Jacobian d f / d x by central differences.
    Eigen::Matrix3d jac;
    bool jac_ok = true;
    for (int j = 0; j < 3 && jac_ok; ++j) {
      const double h = o.fd_relative_step * std::max(std::abs(x(j)), typical(j));
      Vec3d xp = x;
      Vec3d xm = x;
      xp(j) += h;
      xm(j) -= h;
      HsteFlight fp;
      HsteFlight fm;
      jac_ok = try_flight(model, start, xp, fp, res.trajectories) &&
               try_flight(model, start, xm, fm, res.trajectories);
      if (jac_ok) jac.col(j) = (errors(fp, target) - errors(fm, target)) / (2.0 * h);
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jac);
    if (!jac_ok || !lu.isInvertible()) {
      res.history.push_back(it);
      res.message = jac_ok ? "singular Jacobian" : "a flight of the finite differences failed";
      break;
    }
    const Vec3d dx = -lu.solve(e);  // eq. 48 with K = 1
    ++res.iterations;
    double k = 1.0;
    bool accepted = false;
    for (int half = 0; half <= o.max_halvings; ++half, k *= 0.5) {
      const Vec3d x_try = x + k * dx;
      HsteFlight f_try;
      if (!try_flight(model, start, x_try, f_try, res.trajectories)) continue;
      const Vec3d e_try = errors(f_try, target);
      const double phi_try = merit(e_try);
      if (phi_try <= (1.0 - 1e-4 * k) * phi || done(e_try)) {
        x = x_try;
        flight = f_try;
        e = e_try;
        phi = phi_try;
        accepted = true;
        break;
      }
    }
    it.k_factor = accepted ? k : 0.0;
    res.history.push_back(it);
    if (!accepted) {
      res.message = "no K >= 2^-" + std::to_string(o.max_halvings) + " reduced the residual";
      res.history.push_back({to_controls(x), e(0), e(1), e(2), phi, 0.0});
      break;
    }
  }
  res.controls = to_controls(x);
  res.flight = flight;
  return res;
}

}  // namespace

namespace {

/// The first-stage flight, or nothing (with `why` set) when it fails (e.g. a crash).
std::optional<HsteState> first_stage_or_failure(const HsteModel& model, std::string& why) {
  try {
    return model.fly_first_stage();
  } catch (const NumericalError& e) {
    why = e.what();
  } catch (const env::OutOfRange& e) {
    why = e.what();
  }
  why = "the first-stage flight failed: " + why;
  return std::nullopt;
}

}  // namespace

HsteNewtonResult solve_end_conditions(const HsteModel& model, const HsteTarget& target,
                                      const HsteNewtonOptions& options) {
  HsteNewtonResult failed;
  const std::optional<HsteState> start = first_stage_or_failure(model, failed.message);
  if (!start) return failed;
  return solve_from(model, *start, target, initial_controls(model, *start, target), options);
}

HsteNewtonResult solve_end_conditions(const HsteModel& model, const HsteTarget& target,
                                      const HsteControls& x0, const HsteNewtonOptions& options) {
  HsteNewtonResult failed;
  const std::optional<HsteState> start = first_stage_or_failure(model, failed.message);
  if (!start) return failed;
  return solve_from(model, *start, target, x0, options);
}

}  // namespace simspace::hste

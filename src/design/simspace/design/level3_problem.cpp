#include "simspace/design/level3_problem.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::design {
namespace {

namespace fs = std::filesystem;
constexpr double k_deg = constants::k_deg;
constexpr double k_equatorial_radius_m = constants::wgs84::k_a_m;

std::string km(double m) { return fmt::format("{:.6f} km", m / 1e3); }

/// The orbit as constraints. A near-circular target is a semi-major axis and an eccentricity
/// bound (eccentricity is not differentiable at 0, so perigee and apogee equalities would put
/// the optimum on a kink); an elliptic one its perigee and apogee altitudes. Each tolerance is
/// a quarter of the target's, so the 6-DOF check flight has room.
std::string orbit_constraints(const TargetOrbit& t, bool inclination) {
  std::string c;
  if (t.speed_m_s) {
    // A thousandth of the 6-DOF tolerance: the lift-off mass moves by about m0 / c per m/s.
    return fmt::format("  - {{name: speed, variable: v_inertial, at: end, equals: {:.10g} m/s, "
                       "tolerance: {:.6g} m/s, scale: 10 m/s}}\n", *t.speed_m_s,
                       1e-3 * t.speed_tolerance_m_s);
  }
  const double a = k_equatorial_radius_m + 0.5 * (t.perigee_altitude_m + t.apogee_altitude_m);
  if (t.apogee_altitude_m - t.perigee_altitude_m < t.tolerance_m) {
    const double e_max = 0.5 * t.tolerance_m / a;
    c += fmt::format("  - {{name: semi_major_axis, variable: orbit_a, at: end, equals: {}, "
                     "tolerance: {}, scale: 10 km}}\n", km(a), km(0.1 * t.tolerance_m));
    c += fmt::format("  - {{name: eccentricity, variable: orbit_e, at: end, max: {:.6g}, "
                     "tolerance: {:.3g}, scale: {:.3g}}}\n", e_max, 0.05 * e_max, 3.0 * e_max);
  } else {
    c += fmt::format("  - {{name: perigee, variable: perigee_altitude, at: end, equals: {}, "
                     "tolerance: {}, scale: 10 km}}\n", km(t.perigee_altitude_m), km(0.25 * t.tolerance_m));
    c += fmt::format("  - {{name: apogee, variable: apogee_altitude, at: end, equals: {}, "
                     "tolerance: {}, scale: 10 km}}\n", km(t.apogee_altitude_m), km(0.25 * t.tolerance_m));
  }
  if (!inclination) return c;
  c += fmt::format("  - {{name: inclination, variable: orbit_i, at: end, equals: {:.8g} deg, "
                   "tolerance: {:.6g} deg, scale: 1 deg}}\n",
                   t.inclination_rad / k_deg, 0.25 * t.inclination_tolerance_rad / k_deg);
  return c;
}

/// A maximum along the path: `limit` in `unit` (its value in it: limit / factor), tolerance
/// k_limit_relative_tolerance of it, scale a tenth of it.
std::string max_constraint(const char* name, const char* variable, double limit, double factor,
                           const char* unit) {
  const double v = limit / factor;
  return fmt::format("  - {{name: {}, variable: {}, max: {:.8g}{}, tolerance: {:.6g}{}, scale: {:.6g}{}}}\n",
                     name, variable, v, unit, k_limit_relative_tolerance * v, unit, 0.1 * v, unit);
}

std::string limit_constraints(const FlightLimits& l) {
  std::string c;
  if (l.max_dynamic_pressure_pa) c += max_constraint("max_q", "qbar", *l.max_dynamic_pressure_pa, 1e3, " kPa");
  if (l.max_axial_load_factor) {
    c += max_constraint("max_axial_load", "axial_load_factor", *l.max_axial_load_factor, 1.0, "");
  }
  if (l.max_q_alpha_pa_rad) c += max_constraint("max_q_alpha", "q_alpha", *l.max_q_alpha_pa_rad, 1.0, " Pa*rad");
  if (l.min_propellant_reserve_kg) {
    c += fmt::format("  - {{name: propellant_reserve, variable: propellant, at: end, min: {:.8g} kg, "
                     "tolerance: {} kg, scale: 10 kg}}\n", *l.min_propellant_reserve_kg,
                     k_reserve_tolerance_kg);
  }
  return c;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string payload_variable(const DesignRequirements& req, const Level3State& s) {
  const double p = s.payload_kg;
  return fmt::format(
      "  - {{name: payload, key: \"vehicle.items[0].mass\", initial: {:.10g} kg, lower: {:.6g} kg, "
      "upper: {:.6g} kg, scale: {:.6g} kg}}\n",
      p, req.payload_lower_kg, std::max(req.payload_upper_kg, 2.0 * p), std::max(1.0, 0.1 * p));
}

/// V': the payload (when `with_payload`) and the template's free values.
std::string trajectory_variables(const DesignRequirements& req, const Level3State& s,
                                 bool with_payload = true) {
  std::string t = with_payload ? payload_variable(req, s) : "";
  for (std::size_t i = 0; i < req.trajectory.size(); ++i) {
    const TrajectoryVariable& v = req.trajectory[i];
    t += fmt::format("  - {{name: {}, key: {}, lower: {}, upper: {}", v.name, quoted(v.key), v.lower,
                     v.upper);
    if (!v.scale.empty()) t += ", scale: " + v.scale;
    if (!s.initial[i].empty()) t += ", initial: " + s.initial[i];
    t += "}\n";
  }
  return t;
}

/// V'': each stage's propellant change d_j (offset mode), its dry mass moving by
/// eps_j / (1 - eps_j) d_j with it (the structural ratio of the requirements); with
/// max_payload also the payload.
std::string profile_variables(const DesignRequirements& req, const Level3State& s,
                              bool with_payload = true) {
  std::string t = with_payload && req.objective == DesignObjective::max_payload ? payload_variable(req, s) : "";
  for (std::size_t j = 0; j < req.stages.size(); ++j) {
    const double eps = req.stages[j].structural_ratio;
    const double mp = s.stages[j].propellant_kg;
    t += fmt::format("  - {{name: {}_propellant, mode: offset, keys: [\"vehicle.stages[{}].propellant.mass\", "
                     "{{key: \"vehicle.stages[{}].dry.mass\", coefficient: {:.12g}}}], lower: {:.6g} kg, "
                     "upper: {:.6g} kg, scale: {:.6g} kg}}\n",
                     req.stages[j].name, j, j, eps / (1.0 - eps), -req.profile_step * mp,
                     req.profile_step * mp, 0.05 * mp);
  }
  return t;
}

std::string map_text(const std::vector<std::pair<std::string, std::string>>& entries,
                     const std::string& indent) {
  std::string t;
  for (const auto& [k, v] : entries) t += indent + quoted(k) + ": " + v + "\n";
  return t;
}

std::string solver_text(const Level3Pass& pass) {
  std::map<std::string, std::string> s{{"method", "\"nlopt:LD_SLSQP\""}, {"differences", "forward"},
                                       {"difference_step", "1e-7"}, {"gradient_tol", "1e-6"},
                                       {"x_tol", "1e-5"},
                                       {"max_runs", std::to_string(pass.max_runs)}};
  for (const auto& [k, v] : pass.solver) s[k] = v;
  std::string t = "solver:\n";
  for (const auto& [k, v] : s) t += "  " + k + ": " + v + "\n";
  return t;
}

/// Whether two runs' rows are equal, NaN (a column the run does not record) equal to NaN.
bool same_rows(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (!std::equal(a[r].begin(), a[r].end(), b[r].begin(), b[r].end(), [](double x, double y) {
          return x == y || (std::isnan(x) && std::isnan(y));
        })) {
      return false;
    }
  }
  return true;
}

/// Throws when a free value changes nothing a run records (every row the same): such
/// a value cannot be optimised and would hide a misspelt key or a phase the flight never
/// reaches. Each value is moved by a twentieth of its range into the interior.
void check_effects(const DesignRequirements& req, const io::MissionProblem& p) {
  const std::vector<double> x0 = [&] {
    std::vector<double> x;
    for (const trajopt::DesignVariable& v : p.nlp.variables) x.push_back(v.initial);
    return x;
  }();
  const sim::RunResult base = p.nlp.simulate(x0);
  for (std::size_t i = 1; i < x0.size(); ++i) {
    const trajopt::DesignVariable& v = p.nlp.variables[i];
    std::vector<double> x = x0;
    const double step = 0.05 * (v.upper - v.lower);
    x[i] = x0[i] + step <= v.upper ? x0[i] + step : x0[i] - step;
    const sim::RunResult moved = p.nlp.simulate(x);
    const bool same = same_rows(moved.trajectory.rows, base.trajectory.rows);
    if (same) {
      const TrajectoryVariable& tv = req.trajectory[i - 1];
      SourceLocation at = tv.where;
      at.key += ".key";
      throw InputError(at, fmt::format("the free value '{}' ({}) has no effect on the flight: "
                                       "moved from {} to {} (SI), every output row of the run is the same",
                                       tv.name, tv.key, x0[i], x[i]));
    }
  }
}

/// Design value i of `p` as a quantity in its key's unit, as the optimised mission writes it.
std::string value_text(const io::MissionProblem& p, std::size_t i, double value_si) {
  return io::quantity_text(value_si, p.keys[i].dim, p.keys[i].keys[0].unit);
}

/// Carries a step's optimum into the state: V' into the trajectory values and the payload,
/// V'' into the stage masses (the offsets of the profile variables).
void apply_optimum(const DesignRequirements& req, const io::MissionProblem& p,
                   const std::vector<double>& x, Level3Step step, Level3State& state) {
  if (step == Level3Step::trajectory) {
    state.payload_kg = x[0];
    for (std::size_t i = 1; i < x.size(); ++i) state.initial[i - 1] = value_text(p, i, x[i]);
    return;
  }
  std::size_t i = 0;
  if (req.objective == DesignObjective::max_payload) state.payload_kg = x[i++];
  if (step == Level3Step::joint) {
    for (std::size_t k = 0; k < req.trajectory.size(); ++k, ++i) state.initial[k] = value_text(p, i, x[i]);
  }
  for (std::size_t j = 0; j < req.stages.size(); ++j, ++i) {
    const double eps = req.stages[j].structural_ratio;
    state.stages[j].propellant_kg += x[i];
    state.stages[j].structure_kg += eps / (1.0 - eps) * x[i];
  }
}

/// Solves `p`; when that does not converge, once more with a ten times larger difference step
/// (a 6-DOF flight's small kinks, docs/optimization.md "Level 3", can stall SLSQP at the finer
/// one), keeping the better result. `simulations` counts both solves.
trajopt::MissionNlpResult solve_with_retry(const io::MissionProblem& p) {
  trajopt::MissionNlpResult first = trajopt::solve_mission_nlp(p.nlp, p.options, {});
  if (first.converged) return first;
  trajopt::MissionNlpOptions retry = p.options;
  retry.inner.differences.relative_step *= 10.0;
  trajopt::MissionNlpResult second = trajopt::solve_mission_nlp(p.nlp, retry, {});
  const int total = first.simulations + second.simulations;
  trajopt::MissionNlpResult& kept =
      second.converged || second.best.max_violation < first.best.max_violation ? second : first;
  kept.simulations = total;
  return std::move(kept);
}

}  // namespace

Level3State start_level3(const DesignRequirements& req, const LevelRecord& level2) {
  Level3State s;
  s.stages = with_fixed_motors(req, level2.stages, level2.payload_kg);
  s.payload_kg = level2.payload_kg;
  s.initial.assign(req.trajectory.size(), "");
  return s;
}

std::string level3_problem_text(const DesignRequirements& req, const Level3Pass& pass,
                                const Level3State& state, const std::string& mission, Level3Step step) {
  const bool traj = step == Level3Step::trajectory;
  const bool joint = step == Level3Step::joint;
  std::string t = fmt::format(
      "# Level 3 of {} (simspace design, docs/design.md), {}: {} on the full simulator,\n"
      "# {}-DOF. `simspace optimize` solves this file alone.\nmission: {}\nruns:\n  dof: {}\n",
      req.file.filename().string(),
      traj ? "Alg(J', C', V'), the trajectory"
           : joint ? "the trajectory and the profile at once" : "Alg(J'', C'', V''), the profile",
      traj ? "maximum payload to the target orbit"
           : (req.objective == DesignObjective::min_liftoff_mass ? "minimum lift-off mass for the payload"
                                                                  : "maximum payload for the lift-off mass"),
      pass.dof, mission, pass.dof);
  std::vector<std::pair<std::string, std::string>> set = pass.set;
  if (!traj && req.objective == DesignObjective::min_liftoff_mass) {
    // The payload the profile is sized for, over the trajectory step's (mission.yaml sets it).
    set.emplace_back("vehicle.items[0].mass", fmt::format("{:.10g} kg", state.payload_kg));
  }
  if (!set.empty()) t += "  set:\n" + map_text(set, "    ");
  const bool max_payload = req.objective == DesignObjective::max_payload;
  t += "design_variables:\n" +
       (traj    ? trajectory_variables(req, state)
        : joint ? trajectory_variables(req, state, max_payload) + profile_variables(req, state, false)
                : profile_variables(req, state));
  const bool min_mass = !traj && req.objective == DesignObjective::min_liftoff_mass;
  t += min_mass ? "objective: {minimise: mass, at: start, scale: 100 kg}\n" : "objective: {maximise: payload}\n";
  t += "constraints:\n" + orbit_constraints(req.target, traj || joint) + limit_constraints(req.limits);
  if (!traj && req.objective == DesignObjective::max_payload) {
    t += fmt::format("  - {{name: liftoff_mass, variable: mass, at: start, equals: {:.10g} kg, "
                     "tolerance: 0.5 kg, scale: 100 kg}}\n", req.liftoff_mass_kg);
  }
  return t + solver_text(pass);
}

LevelRecord level3_step(const DesignRequirements& req, const fs::path& dir, int cycle,
                        Level3State& state, const DesignProgress& progress, Level3Step step,
                        std::size_t passes) {
  const bool traj = step == Level3Step::trajectory;
  const auto t0 = std::chrono::steady_clock::now();
  LevelRecord rec;
  rec.level = "3";
  rec.cycle = cycle;
  rec.step = traj ? "trajectory" : step == Level3Step::joint ? "joint" : "profile";
  rec.stages = state.stages;
  state.six_dof_runs_last = 0;
  state.pass_payload_kg.clear();
  state.pass_converged.clear();
  for (std::size_t k = 0; k < std::min(passes, req.level3.size()); ++k) {
    const Level3Pass& pass = req.level3[k];
    const std::string stem = fmt::format("cycle{}_{}{}", cycle, rec.step, k + 1);
    const fs::path file = dir / "level3" / (stem + ".yaml");
    const std::string text = level3_problem_text(
        req, pass, state, step == Level3Step::profile ? "../mission.yaml" : "../mission_template.yaml", step);
    {
      std::ofstream out(file);
      out << text;
    }
    const io::ConfigNode root = io::parse_config(text, file);
    state.problem = io::load_mission_problem(root, file);
    root.require_all_used();
    if (cycle == 1 && k == 0 && traj) check_effects(req, *state.problem);
    state.last = solve_with_retry(*state.problem);
    io::write_mission_optimisation(*state.problem, state.last, dir / "level3" / stem);
    apply_optimum(req, *state.problem, state.last.values_si, step, state);
    rec.runs += state.last.simulations;
    state.pass_payload_kg.push_back(state.payload_kg);
    state.pass_converged.push_back(state.last.converged);
    if (pass.dof == 6) state.six_dof_runs_last += state.last.simulations;
    progress(fmt::format("  level 3 cycle {} {} pass {} ({}-DOF): payload {:.3f} kg, lift-off {:.1f} kg, "
                         "constraint miss {:.3g} x tol, {} runs, {}", cycle, rec.step, k + 1, pass.dof,
                         state.payload_kg, ignition_mass_kg(state.stages, 0, req, state.payload_kg),
                         state.last.best.max_violation, state.last.simulations,
                         state.last.converged ? "converged" : "NOT converged: " + state.last.message));
  }
  if (traj) {
    std::ofstream out(dir / "mission.yaml");
    out << io::optimised_mission_text(*state.problem, state.last.values_si, dir);
  }
  rec.stages = state.stages;
  rec.payload_kg = state.payload_kg;
  rec.liftoff_mass_kg = ignition_mass_kg(rec.stages, 0, req, rec.payload_kg);
  rec.max_violation = state.last.best.max_violation;
  rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rec;
}

}  // namespace simspace::design

#include "simspace/design/design_job.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <functional>
#include <optional>
#include <sstream>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/design/level3_problem.hpp"
#include "simspace/hste/sizing_study.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/staging/staging.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::design {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double k_g0 = constants::k_g0_m_s2;
constexpr double k_deg = constants::k_deg;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw InputError("output", "cannot write " + file.string());
}

double items_kg(const DesignRequirements& req) {
  double m = 0.0;
  for (const ItemRequirement& it : req.items) m += it.mass_kg;
  return m;
}

/// What the staging carries above its top stage: the payload, the items no stage drops and the
/// propellant reserve.
double carried_kg(const DesignRequirements& req, double payload_kg) {
  double m = payload_kg + req.limits.min_propellant_reserve_kg.value_or(0.0);
  for (const ItemRequirement& it : req.items) {
    if (it.jettisoned_with < 0) m += it.mass_kg;
  }
  return m;
}

/// The items each stage drops [kg]: in the staging they are its structure (eq. 41-43 know a
/// ratio per stage, so a fixed mass enters as the ratio it gives at the stage's last size:
/// eps'_j = (ms_j + d_j) / (ms_j + d_j + mp_j), iterated with the sizing).
std::vector<double> dropped_kg(const DesignRequirements& req) {
  std::vector<double> d(req.stages.size(), 0.0);
  for (const ItemRequirement& it : req.items) {
    if (it.jettisoned_with >= 0) d[it.jettisoned_with] += it.mass_kg;
  }
  return d;
}

std::vector<double> effective_ratios(const DesignRequirements& req, const std::vector<StageMasses>* m) {
  const std::vector<double> d = dropped_kg(req);
  std::vector<double> eps;
  for (std::size_t j = 0; j < req.stages.size(); ++j) {
    const double e = req.stages[j].structural_ratio;
    if (m == nullptr || d[j] == 0.0) {
      eps.push_back(e);
      continue;
    }
    const double ms = (*m)[j].structure_kg + d[j];
    eps.push_back(ms / (ms + (*m)[j].propellant_kg));
  }
  return eps;
}

double liftoff_kg(const DesignRequirements& req, const std::vector<StageMasses>& s, double payload) {
  return ignition_mass_kg(s, 0, req, payload);
}

// ---- Levels 1 and 2: the HSTE sizing study --------------------------------------------------

hste::SizingStudy hste_study(const DesignRequirements& req, int level, double payload_total_kg,
                             const std::vector<double>& eps) {
  hste::SizingStudy study;
  study.level = level;
  study.staging.payload_kg = payload_total_kg;
  study.staging.ideal_velocity_m_s = req.hste.first_ideal_velocity_m_s;
  hste::StudyTrajectory tr;
  for (std::size_t j = 0; j < req.stages.size(); ++j) {
    const StageRequirement& s = req.stages[j];
    study.staging.stages.push_back({k_g0 * s.isp_vacuum_s, eps[j]});
    hste::StudyStage st;
    st.isp_sl_s = s.isp_sea_level_s;
    st.thrust = {hste::StudyThrust::Kind::thrust_to_weight, s.thrust_to_weight};
    st.reference_area_m2 = reference_area_m2(req);
    st.drag_coefficient = s.drag_coefficient;
    tr.stages.push_back(st);
  }
  tr.atmosphere = io::read_atmosphere(nullptr);
  tr.profile.vertical_rise_s = req.hste.vertical_rise_s;
  tr.profile.pitch_over_s = req.hste.pitch_over_s;
  tr.profile.pitch_over_alpha_rad = req.hste.kick_rad;
  tr.profile.inclination_rad = req.target.inclination_rad;
  // Injection at the target's perigee, horizontally, at the ellipse's perigee speed.
  const double mu = tr.earth.g0_m_s2 * tr.earth.radius_m * tr.earth.radius_m;
  const double rp = tr.earth.radius_m + req.target.perigee_altitude_m;
  const double ra = tr.earth.radius_m + req.target.apogee_altitude_m;
  if (req.hste.injection_altitude_m) {
    const double r = tr.earth.radius_m + *req.hste.injection_altitude_m;
    tr.altitude_m = *req.hste.injection_altitude_m;
    tr.speed_m_s = std::sqrt(mu / r);
  } else {
    tr.altitude_m = req.target.perigee_altitude_m;
    tr.speed_m_s = std::sqrt(mu * (2.0 / rp - 2.0 / (rp + ra)));
  }
  tr.flight_path_rad = 0.0;
  tr.level2.mass_tol_kg = 0.1;
  // Under-relaxed and longer than the defaults (1, 30): at those the SLV-3-class sizing stopped
  // on 30 iterations without settling. It still does not converge there (docs/design.md).
  tr.level2.relaxation = 0.5;
  tr.level2.max_iterations = 60;
  study.trajectory = tr;
  return study;
}

/// The stages' own masses from a sizing in which stage j's structure includes what it drops
/// and the payload includes the propellant reserve (loaded in the top stage).
std::vector<StageMasses> own_masses(const DesignRequirements& req, std::vector<StageMasses> m) {
  const std::vector<double> d = dropped_kg(req);
  for (std::size_t j = 0; j < m.size(); ++j) m[j].structure_kg -= d[j];
  m.back().propellant_kg += req.limits.min_propellant_reserve_kg.value_or(0.0);
  return m;
}

std::vector<StageMasses> masses_of(const DesignRequirements& req, const staging::StagingResult& s) {
  std::vector<StageMasses> m;
  for (const staging::StageSizing& st : s.stages) m.push_back({st.propellant_kg, st.structure_kg});
  return own_masses(req, m);
}

std::vector<StageMasses> masses_of(const DesignRequirements& req, const hste::HsteVehicle& v) {
  std::vector<StageMasses> m;
  for (const hste::HsteStage& st : v.stages) m.push_back({st.propellant_kg, st.structure_kg});
  return own_masses(req, m);
}

/// The payload (and items) a staging sized for, and the split for max_payload: the staging
/// optimum scales with its payload (eq. 41-43 are homogeneous in the masses), so the vehicle
/// of lift-off mass M carries M / G.
struct Sized {
  std::vector<StageMasses> stages;
  double payload_kg = 0.0;
};

Sized to_objective(const DesignRequirements& req, std::vector<StageMasses> stages,
                   double payload_kg) {
  if (req.objective == DesignObjective::min_liftoff_mass) return {stages, req.payload_kg};
  double stage_sum = 0.0;
  for (const StageMasses& s : stages) stage_sum += s.propellant_kg + s.structure_kg;
  const double k = (req.liftoff_mass_kg - items_kg(req)) / (stage_sum + payload_kg);
  for (StageMasses& s : stages) {
    s.propellant_kg *= k;
    s.structure_kg *= k;
  }
  return {stages, k * payload_kg};
}

void check_staging(const DesignRequirements& req, const staging::StagingResult& s, int level) {
  if (s.status == staging::StagingStatus::optimal) return;
  throw InputError(req.target_where,
                   fmt::format("level {}: no vehicle of these stages reaches the target orbit: {} "
                               "(the stages' largest ideal velocity, with no payload, is {:.0f} m/s)",
                               level, s.message, s.max_ideal_velocity_m_s));
}

/// One HSTE sizing study of `level` with the ratios `eps`: the stages' masses.
std::vector<StageMasses> sized_masses(const DesignRequirements& req, int level,
                                      const std::vector<double>& eps, LevelRecord& rec) {
  const hste::SizingStudy study = hste_study(req, level, carried_kg(req, req.payload_kg), eps);
  const hste::SizingStudyResult r = hste::run_sizing_study(study);
  check_staging(req, r.analytic, level);
  if (level == 1) {
    if (!r.discrete || !r.discrete->converged) {
      throw InputError(req.stages_where,
                       "level 1: the HSTE sizing found no vehicle that reaches the target orbit: " +
                           (r.discrete ? r.discrete->message : std::string("no trajectory")));
    }
    rec.runs += static_cast<int>(r.discrete->history.size());
    return masses_of(req, r.discrete->staging);
  }
  if (!r.losses) throw InputError(req.stages_where, "level 2: no trajectory");
  rec.runs += static_cast<int>(r.losses->history.size());
  if (!r.losses->converged) {
    // Level 3 starts from level 1's design instead; levels.csv says so.
    rec.step = "losses_not_converged";
    rec.note = "the staging with losses did not converge (" + r.losses->message +
               "): level 1's design is kept";
    return masses_of(req, r.discrete ? r.discrete->staging : r.losses->level1.staging);
  }
  return masses_of(req, r.losses->vehicle);
}

/// A speed target's levels 1 and 2: the analytic staging (eq. 41-43) for that ideal velocity.
std::vector<StageMasses> analytic_masses(const DesignRequirements& req, int level,
                                         const std::vector<double>& eps, LevelRecord& rec) {
  staging::StagingProblem sp;
  sp.payload_kg = carried_kg(req, req.payload_kg);
  sp.ideal_velocity_m_s = *req.target.speed_m_s;
  for (std::size_t j = 0; j < req.stages.size(); ++j) {
    sp.stages.push_back({k_g0 * req.stages[j].isp_vacuum_s, eps[j]});
  }
  const staging::StagingResult s = staging::min_liftoff_mass_staging(sp);
  check_staging(req, s, level);
  rec.runs += s.iterations;
  return masses_of(req, s);
}

/// Level 1 or 2: the sizing, repeated until the ratios of the stages that drop items settle.
LevelRecord level_1_or_2(const DesignRequirements& req, int level) {
  const auto t0 = std::chrono::steady_clock::now();
  LevelRecord rec;
  rec.level = std::to_string(level);
  rec.step = level == 1 ? "sizing" : "losses";
  if (req.target.speed_m_s) {
    rec.step = "analytic";
    if (level == 2) rec.note = "a speed target has no HSTE trajectory: level 2 is the analytic staging";
  }
  const auto size = [&](const std::vector<double>& eps) {
    return req.target.speed_m_s ? analytic_masses(req, level, eps, rec) : sized_masses(req, level, eps, rec);
  };
  std::vector<StageMasses> m = size(effective_ratios(req, nullptr));
  for (int k = 0; k < 8 && !req.items.empty(); ++k) {
    const std::vector<StageMasses> next = size(effective_ratios(req, &m));
    double moved = 0.0;
    for (std::size_t j = 0; j < m.size(); ++j) {
      moved = std::max(moved, std::abs(next[j].propellant_kg - m[j].propellant_kg));
    }
    m = next;
    if (moved < 0.01) break;
  }
  const Sized sized = to_objective(req, m, req.payload_kg);
  rec.stages = sized.stages;
  rec.payload_kg = sized.payload_kg;
  rec.liftoff_mass_kg = liftoff_kg(req, rec.stages, rec.payload_kg);
  rec.seconds = seconds_since(t0);
  return rec;
}

// ---- Flying a design in 6-DOF ----------------------------------------------------------------

/// Flies `mission_file` in 6-DOF as `simspace run` would.
OrbitMiss fly_6dof(const DesignRequirements& req, const fs::path& mission_file) {
  const std::vector<std::string> dof{"simulation.dof=6"};
  const io::ConfigNode root = io::load_config(mission_file, dof);
  const io::MissionBuild build = io::build_mission_parts(root);
  const sim::RunResult run = io::fly_mission(build).result;
  OrbitMiss m;
  m.flown = true;
  m.completed = run.status == sim::RunStatus::completed;
  m.status = sim::to_string(run.status) + (run.message.empty() ? "" : ": " + run.message);
  if (run.trajectory.rows.empty()) return m;
  const std::vector<double>& last = run.trajectory.rows.back();
  m.perigee_altitude_m = last[sim::column_index("perigee_altitude")];
  m.apogee_altitude_m = last[sim::column_index("apogee_altitude")];
  m.inclination_rad = last[sim::column_index("orbit_i")];
  m.perigee_miss_m = m.perigee_altitude_m - req.target.perigee_altitude_m;
  m.apogee_miss_m = m.apogee_altitude_m - req.target.apogee_altitude_m;
  m.inclination_miss_rad = m.inclination_rad - req.target.inclination_rad;
  m.speed_m_s = last[sim::column_index("v_inertial")];
  m.speed_miss_m_s = m.speed_m_s - req.target.speed_m_s.value_or(m.speed_m_s);
  m.speed_target = req.target.speed_m_s.has_value();
  if (m.speed_target) m.perigee_miss_m = m.apogee_miss_m = m.inclination_miss_rad = 0.0;
  auto largest = [&](std::string_view column) {
    double v = 0.0;
    for (double x : run.trajectory.column(column)) {
      if (std::isfinite(x)) v = std::max(v, x);
    }
    return v;
  };
  m.max_dynamic_pressure_pa = largest("qbar");
  m.max_axial_load_factor = largest("axial_load_factor");
  m.max_q_alpha_pa_rad = largest("q_alpha");
  m.propellant_left_kg = last[sim::column_index("propellant")];
  return m;
}

/// Whether the 6-DOF flight of `m` keeps every limit (within the tolerances level 3 solves
/// them to, level3_problem.hpp).
bool limits_met(const FlightLimits& l, const OrbitMiss& m) {
  auto under = [](const std::optional<double>& limit, double v) {
    return !limit || v <= (1.0 + k_limit_relative_tolerance) * *limit;
  };
  return under(l.max_dynamic_pressure_pa, m.max_dynamic_pressure_pa) &&
         under(l.max_axial_load_factor, m.max_axial_load_factor) &&
         under(l.max_q_alpha_pa_rad, m.max_q_alpha_pa_rad) &&
         (!l.min_propellant_reserve_kg || m.propellant_left_kg >= *l.min_propellant_reserve_kg - k_reserve_tolerance_kg);
}

/// A design meets the requirements when its 6-DOF flight reaches the orbit within the
/// tolerances and keeps the limits, level 3's constraints are within their tolerances and it
/// carries the payload.
bool meets(const DesignRequirements& req, const LevelRecord& r) {
  const OrbitMiss& m = r.miss;
  const bool payload = req.objective == DesignObjective::max_payload ||
                       r.payload_kg >= req.payload_kg - req.payload_tolerance_kg;
  const bool target = req.target.speed_m_s
                          ? std::abs(m.speed_miss_m_s) <= req.target.speed_tolerance_m_s
                          : m.largest_miss_m() <= req.target.tolerance_m &&
                                std::abs(m.inclination_miss_rad) <= req.target.inclination_tolerance_rad;
  return m.completed && target && limits_met(req.limits, m) && r.max_violation <= 1.0 && payload;
}

/// Saves a trajectory step's vehicle and mission in level3/cycle<c>_design (as written in dir:
/// the mission names dir's template) and keeps the record
/// if it is the best design so far that meets the requirements (lightest, or most payload).
void keep_if_best(const DesignRequirements& req, const fs::path& dir, int cycle,
                  const LevelRecord& r, std::optional<LevelRecord>& best) {
  const fs::path d = dir / "level3" / fmt::format("cycle{}_design", cycle);
  fs::create_directories(d);
  for (const char* f : {"vehicle.yaml", "mission.yaml"}) {
    fs::copy_file(dir / f, d / f, fs::copy_options::overwrite_existing);
  }
  if (!meets(req, r)) return;
  const bool better = !best || (req.objective == DesignObjective::min_liftoff_mass
                                    ? r.liftoff_mass_kg < best->liftoff_mass_kg
                                    : r.payload_kg > best->payload_kg);
  if (better) best = r;
}

double largest_mass_change(const std::vector<StageMasses>& a, const std::vector<StageMasses>& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    d = std::max({d, std::abs(a[j].propellant_kg - b[j].propellant_kg),
                  std::abs(a[j].structure_kg - b[j].structure_kg)});
  }
  return d;
}

// ---- Outputs ---------------------------------------------------------------------------------

std::string levels_csv(const DesignRequirements& req, const std::vector<LevelRecord>& recs) {
  std::string t = "level,cycle,step,liftoff_mass [kg],payload [kg]";
  for (const StageRequirement& s : req.stages) {
    t += fmt::format(",{0}_propellant [kg],{0}_structure [kg]", s.name);
  }
  t += ",flight_6dof,perigee_altitude [km],apogee_altitude [km],inclination [deg],"
       "perigee_miss [km],apogee_miss [km],inclination_miss [deg],max_qbar [kPa],"
       "max_axial_load [g0],propellant_left [kg],max_violation/tolerance,runs,seconds\n";
  for (const LevelRecord& r : recs) {
    t += fmt::format("{},{},{},{:.3f},{:.3f}", r.level, r.cycle, r.step, r.liftoff_mass_kg, r.payload_kg);
    for (const StageMasses& m : r.stages) t += fmt::format(",{:.3f},{:.3f}", m.propellant_kg, m.structure_kg);
    const OrbitMiss& o = r.miss;
    if (!o.flown) {
      t += fmt::format(",not_flown,,,,,,,,,,{:.4g},{},{:.2f}\n", r.max_violation, r.runs, r.seconds);
      continue;
    }
    t += fmt::format(",{},{:.3f},{:.3f},{:.4f},{:.3f},{:.3f},{:.4f},{:.3f},{:.3f},{:.2f},{:.4g},{},{:.2f}\n",
                     o.completed ? "completed" : "not_completed", o.perigee_altitude_m / 1e3,
                     o.apogee_altitude_m / 1e3, o.inclination_rad / k_deg, o.perigee_miss_m / 1e3,
                     o.apogee_miss_m / 1e3, o.inclination_miss_rad / k_deg,
                     o.max_dynamic_pressure_pa / 1e3, o.max_axial_load_factor, o.propellant_left_kg,
                     r.max_violation, r.runs, r.seconds);
  }
  return t;
}

json record_json(const LevelRecord& r) {
  json stages = json::array();
  for (const StageMasses& m : r.stages) {
    stages.push_back({{"propellant_kg", m.propellant_kg}, {"structure_kg", m.structure_kg}});
  }
  return {{"level", r.level}, {"cycle", r.cycle}, {"step", r.step},
          {"liftoff_mass_kg", r.liftoff_mass_kg}, {"payload_kg", r.payload_kg},
          {"stages", stages}, {"flight_6dof", r.miss.status},
          {"perigee_miss_m", r.miss.perigee_miss_m}, {"apogee_miss_m", r.miss.apogee_miss_m},
          {"inclination_miss_deg", r.miss.inclination_miss_rad / k_deg},
          {"speed_miss_m_s", r.miss.speed_miss_m_s},
          {"max_dynamic_pressure_pa", r.miss.max_dynamic_pressure_pa},
          {"propellant_left_kg", r.miss.propellant_left_kg},
          {"max_violation", r.max_violation}, {"runs", r.runs}, {"seconds", r.seconds},
          {"note", r.note}};
}

/// One progress line; `eta_s` < 0 when there is no estimate.
std::string progress_text(const LevelRecord& r, double elapsed_s, double eta_s) {
  const std::string where = r.level == "3" ? fmt::format("level 3 cycle {} {}", r.cycle, r.step)
                                           : fmt::format("level {} ({})", r.level, r.step);
  const std::string miss =
      !r.miss.completed ? "6-DOF flight " + r.miss.status
      : r.miss.speed_target
          ? fmt::format("6-DOF speed miss {:.3f} m/s", r.miss.speed_miss_m_s)
          : fmt::format("6-DOF orbit miss {:.2f} km / {:.2f} km / {:.3f} deg", r.miss.perigee_miss_m / 1e3,
                        r.miss.apogee_miss_m / 1e3, r.miss.inclination_miss_rad / k_deg);
  return fmt::format("{}: lift-off {:.1f} kg, payload {:.3f} kg, {}, constraint miss {:.3g} x tol, "
                     "{} runs, {:.1f} s elapsed{}{}",
                     where, r.liftoff_mass_kg, r.payload_kg, miss, r.max_violation, r.runs, elapsed_s,
                     eta_s < 0.0 ? "" : fmt::format(", ETA at most {:.0f} s", eta_s),
                     r.note.empty() ? "" : "\n  " + r.note);
}

/// Level 3's steps in order, with what they share.
struct Level3Run {
  const DesignRequirements& req;
  const fs::path& dir;
  const DesignProgress& progress;
  DesignResult& res;
  Level3State& state;
  std::optional<LevelRecord> best;
  std::function<void(LevelRecord)> record;

  /// Alg(J', C', V') on the vehicle in dir/vehicle.yaml with the first `passes` passes, its
  /// optimum flown in 6-DOF.
  LevelRecord trajectory(int cycle, std::size_t passes) {
    LevelRecord traj = level3_step(req, dir, cycle, state, progress, Level3Step::trajectory, passes);
    res.six_dof_runs += state.six_dof_runs_last;
    traj.miss = fly_6dof(req, dir / "mission.yaml");
    record(traj);
    keep_if_best(req, dir, cycle, traj, best);
    return traj;
  }

  /// A step that re-sizes the vehicle (Alg(J'', C'', V''), or the joint step: V' and V'' at
  /// once) on the first pass, for `payload_kg` (min_liftoff_mass; max_payload: its own), from
  /// where the last steps left it; writes the new vehicle. Returns the largest stage-mass move.
  double resize(int cycle, Level3Step step, double payload_kg) {
    const std::vector<StageMasses> before = state.stages;
    if (req.objective == DesignObjective::min_liftoff_mass) state.payload_kg = payload_kg;
    LevelRecord r = level3_step(req, dir, cycle, state, progress, step, 1);
    res.six_dof_runs += state.six_dof_runs_last;
    const double moved = largest_mass_change(state.stages, before);
    r.miss.status = fmt::format("not flown: stage masses moved by up to {:.2f} kg", moved);
    record(r);
    write_text(dir / "vehicle.yaml",
               vehicle_text(req, state.stages, state.payload_kg, fmt::format("level 3 cycle {}", cycle)));
    return moved;
  }

  /// One cycle on the first pass; true when it settled (masses still, payload carried).
  bool cycle(int cycle) {
    const LevelRecord traj = trajectory(cycle, 1);
    const bool carried = req.objective == DesignObjective::max_payload ||
                         traj.payload_kg >= req.payload_kg - req.payload_tolerance_kg;
    if (cycle == req.max_cycles && req.level3.size() == 1) return false;
    return resize(cycle, Level3Step::profile, req.payload_kg) <= req.mass_tolerance_kg && carried;
  }

  /// A round with every pass. Done when the full model carries the payload to within its
  /// tolerance. Otherwise the profile is sized, on the first pass, for the payload that should
  /// make the full model carry the required one: the first round corrects by the first pass's
  /// bias (its payload minus the last pass's, both converged), later rounds by the secant
  /// through the (sized for, carried) pairs of the rounds so far. The best design met so far
  /// stays the answer either way.
  bool final_round(int& cycle, bool last) {
    const LevelRecord traj = trajectory(cycle, req.level3.size());
    if (last || req.objective == DesignObjective::max_payload ||
        std::abs(traj.payload_kg - req.payload_kg) <= req.payload_tolerance_kg) {
      return true;
    }
    rounds.emplace_back(sized_for, traj.payload_kg);
    const double aim = req.payload_kg + 0.5 * req.payload_tolerance_kg;
    double slope = 1.0;  // carried per kg sized for
    if (rounds.size() >= 2) {
      const auto& [s0, p0] = rounds[rounds.size() - 2];
      const auto& [s1, p1] = rounds.back();
      if (s1 != s0) slope = std::clamp((p1 - p0) / (s1 - s0), 0.5, 2.0);
      sized_for = s1 + (aim - p1) / slope;
    } else {
      const double bias = state.pass_converged.front() && state.pass_converged.back()
                              ? state.pass_payload_kg.front() - state.pass_payload_kg.back()
                              : 0.0;
      sized_for = aim + bias;
    }
    progress(fmt::format("  the full model carries {:.3f} kg: the profile is sized for {:.3f} kg on "
                         "the first pass", traj.payload_kg, sized_for));
    for (int k = 0; k < req.max_cycles; ++k) {
      if (resize(cycle, Level3Step::profile, sized_for) <= req.mass_tolerance_kg) break;
      (void)trajectory(++cycle, 1);
    }
    return false;
  }

  /// The payload the vehicle was last sized for, and per full round (sized for, carried).
  double sized_for = 0.0;
  std::vector<std::pair<double, double>> rounds;
};

}  // namespace

double OrbitMiss::largest_miss_m() const {
  if (!completed) return std::numeric_limits<double>::infinity();
  return std::max(std::abs(perigee_miss_m), std::abs(apogee_miss_m));
}

namespace {

void copy_template(const DesignRequirements& req, const fs::path& dir) {
  std::ifstream in(req.mission_template);
  std::stringstream text;
  text << in.rdbuf();
  write_text(dir / "mission_template.yaml",
             "# The mission template of " + req.file.filename().string() +
                 " (simspace design): flown by every level's vehicle.yaml.\n" + text.str());
}

/// Why the written design misses its requirements (empty when it meets them).
std::string miss_text(const DesignRequirements& req, const LevelRecord& r) {
  const OrbitMiss& m = r.miss;
  if (meets(req, r)) return "";
  if (m.speed_target) {
    return fmt::format("; the final design MISSES the target: {}, speed {:.3f} m/s off (tolerance "
                       "{:.3f} m/s), largest constraint miss {:.3g} x its tolerance",
                       m.status, m.speed_miss_m_s, req.target.speed_tolerance_m_s, r.max_violation);
  }
  return fmt::format("; the final design MISSES the target: {}, perigee {:.2f} km, apogee {:.2f} km, "
                     "inclination {:.3f} deg off (tolerance {:.2f} km, {:.3f} deg), largest "
                     "constraint miss {:.3g} x its tolerance",
                     m.status, m.perigee_miss_m / 1e3, m.apogee_miss_m / 1e3,
                     m.inclination_miss_rad / k_deg, req.target.tolerance_m / 1e3,
                     req.target.inclination_tolerance_rad / k_deg, r.max_violation);
}

/// The answer: the best design that meets the requirements, else the last one flown; its
/// vehicle and mission are copied into `dir`.
const LevelRecord& written_design(const fs::path& dir, const DesignResult& res,
                                  const std::optional<LevelRecord>& best) {
  const LevelRecord* chosen = best ? &*best : nullptr;
  for (const LevelRecord& r : res.records) {
    if (r.step == "trajectory" && !best) chosen = &r;
  }
  const fs::path from = dir / "level3" / fmt::format("cycle{}_design", chosen->cycle);
  for (const char* f : {"vehicle.yaml", "mission.yaml"}) {
    fs::copy_file(from / f, dir / f, fs::copy_options::overwrite_existing);
  }
  return *chosen;
}

void write_summary(const DesignRequirements& req, const fs::path& dir, const DesignResult& res,
                   const LevelRecord& written) {
  write_text(dir / "levels.csv", levels_csv(req, res.records));
  json levels = json::array();
  for (const LevelRecord& r : res.records) levels.push_back(record_json(r));
  const json summary = {{"requirements", req.file.string()}, {"name", req.name}, {"met", res.met},
                        {"message", res.message}, {"levels", levels},
                        {"six_dof_runs", res.six_dof_runs}, {"seconds", res.seconds},
                        {"liftoff_mass_kg", written.liftoff_mass_kg}, {"final_cycle", res.final_cycle},
                        {"payload_kg", written.payload_kg}};
  write_text(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace

DesignResult run_design(const DesignRequirements& req, const fs::path& dir,
                        const DesignProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignResult res;
  fs::create_directories(dir / "level3");
  copy_template(req, dir);
  double level3_start_s = -1.0;
  // The ETA of level 3: the mean time of its cycles so far times the cycles and rounds that
  // may still come (an upper bound: the cycles usually settle sooner).
  auto record = [&](LevelRecord r) {
    res.records.push_back(r);
    const double now = seconds_since(t0);
    double eta = -1.0;
    if (r.level == "3" && level3_start_s >= 0.0 && r.cycle > 0) {
      const int left = std::max(0, req.max_cycles + req.full_rounds - r.cycle);
      eta = (now - level3_start_s) / r.cycle * left;
    }
    progress(progress_text(r, now, eta));
  };
  // Levels 1 and 2, each written and flown in 6-DOF on the template's steering.
  for (int level : {1, 2}) {
    LevelRecord r = level_1_or_2(req, level);
    write_text(dir / "vehicle.yaml", vehicle_text(req, r.stages, r.payload_kg, "level " + r.level));
    write_text(dir / "mission.yaml", "include: [mission_template.yaml]\n");
    r.miss = fly_6dof(req, dir / "mission.yaml");
    record(r);
  }
  Level3State state = start_level3(req, res.records.back());
  level3_start_s = seconds_since(t0);
  Level3Run run{req, dir, progress, res, state, {}, record, req.payload_kg, {}};
  // Cycles on the first pass (the fast model) until the design settles, then rounds with every
  // pass (the full model), the profile corrected by the first pass's payload bias.
  int cycle = 1;
  bool settled = false;
  for (; cycle <= req.max_cycles && !settled; ++cycle) settled = run.cycle(cycle);
  res.message = settled ? fmt::format("the design settled in cycle {}: no stage mass moves more "
                                      "than {:.3g} kg", cycle - 1, req.mass_tolerance_kg)
                        : fmt::format("the design did not settle in {} cycles", req.max_cycles);
  if (req.joint) {
    (void)run.resize(cycle++, Level3Step::joint, req.payload_kg);
    // With one pass there are no full rounds: the joint design is flown by a trajectory step.
    if (req.level3.size() == 1) (void)run.trajectory(cycle++, 1);
  }
  // Every round ends with the full model's flight: the last one only verifies.
  for (int round = 0; round < req.full_rounds && req.level3.size() > 1; ++round, ++cycle) {
    if (run.final_round(cycle, round == req.full_rounds - 1)) break;
  }
  const LevelRecord& written = written_design(dir, res, run.best);
  if (run.best) {
    res.message += fmt::format("; the design of cycle {} is written (lift-off {:.1f} kg)",
                               written.cycle, written.liftoff_mass_kg);
  }
  res.final_cycle = written.cycle;
  res.met = meets(req, written);
  res.message += miss_text(req, written);
  res.seconds = seconds_since(t0);
  write_summary(req, dir, res, written);
  return res;
}

}  // namespace simspace::design

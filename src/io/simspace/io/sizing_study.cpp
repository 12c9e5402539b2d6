#include "simspace/io/sizing_study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/hste/hste_sizing.hpp"
#include "simspace/hste/sizing_study.hpp"
#include "simspace/hste/staging_losses.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/staging/staging.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double k_g0 = constants::k_g0_m_s2;

// ---- Reading ------------------------------------------------------------------------------

double ratio_in_open_unit(const ConfigNode& parent, std::string_view key) {
  const ConfigNode& node = parent.at(key, "a structural ratio ms/(ms+mp) in (0, 1)");
  const double v = node.quantity(Dim::dimensionless);
  if (!(v > 0.0 && v < 1.0)) {
    fail_at(node, fmt::format("expected a structural ratio ms/(ms+mp) in (0, 1), got '{}'",
                              node.as_string()));
  }
  return v;
}

staging::StageSpec read_stage(const ConfigNode& node) {
  const bool has_c = node.has("exhaust_speed");
  const bool has_isp = node.has("isp");
  if (has_c == has_isp) {
    fail_at(node, "expected exactly one of 'exhaust_speed' (a speed) or 'isp' (a time)");
  }
  staging::StageSpec s;
  s.exhaust_speed_m_s = has_c ? read_non_negative(node, "exhaust_speed", Dim::speed, false)
                              : k_g0 * read_non_negative(node, "isp", Dim::time, false);
  s.structural_ratio = ratio_in_open_unit(node, "structural_ratio");
  return s;
}

/// A trajectory stage's thrust, as given: thrust-to-weight, vacuum thrust or mass flow.
hste::StudyThrust read_thrust(const ConfigNode& node) {
  const int given =
      int{node.has("thrust_to_weight")} + int{node.has("thrust")} + int{node.has("mass_flow")};
  if (given != 1) {
    fail_at(node,
            "expected exactly one of 'thrust_to_weight', 'thrust' (vacuum, at ignition) "
            "or 'mass_flow'");
  }
  using Kind = hste::StudyThrust::Kind;
  if (node.has("thrust_to_weight")) {
    return {Kind::thrust_to_weight,
            read_non_negative(node, "thrust_to_weight", Dim::dimensionless, false)};
  }
  if (node.has("thrust")) {
    return {Kind::thrust, read_non_negative(node, "thrust", Dim::force, false)};
  }
  return {Kind::mass_flow, read_non_negative(node, "mass_flow", Dim::mass_flow, false)};
}

hste::StudyStage read_trajectory_stage(const ConfigNode& s, const staging::StageSpec& spec) {
  hste::StudyStage out;
  if (s.has("isp_sea_level")) {
    out.isp_sl_s = read_non_negative(s, "isp_sea_level", Dim::time, false);
    if (*out.isp_sl_s > spec.exhaust_speed_m_s / k_g0) {
      fail_at(s.at("isp_sea_level"), "expected a sea-level Isp <= the vacuum Isp of the stage");
    }
  }
  out.thrust = read_thrust(s);
  out.reference_area_m2 = read_non_negative_or(s, "reference_area", Dim::area, 0.0);
  out.drag_coefficient = read_non_negative_or(s, "drag_coefficient", Dim::dimensionless, 0.0);
  return out;
}

hste::StudyTrajectory read_trajectory(const ConfigNode& node,
                                      const std::vector<staging::StageSpec>& staging_stages) {
  hste::StudyTrajectory out;
  const ConfigNode& stages = node.at("stages", "one HSTE entry per stage, bottom first");
  if (!stages.is_sequence() || stages.size() != staging_stages.size()) {
    fail_at(stages, fmt::format("expected a list of {} entries, one per stage of staging.stages",
                                staging_stages.size()));
  }
  if (staging_stages.size() < 2) fail_at(stages, "the HSTE needs at least two stages");
  for (std::size_t i = 0; i < staging_stages.size(); ++i) {
    out.stages.push_back(read_trajectory_stage(stages.element(i), staging_stages[i]));
  }
  out.atmosphere = read_atmosphere(node.find("atmosphere"));  // as in mission files
  if (const ConfigNode* e = node.find("earth")) {
    hste::HsteEarth& earth = out.earth;
    earth.radius_m = read_non_negative_or(*e, "radius", Dim::length, earth.radius_m, false);
    earth.g0_m_s2 = read_non_negative_or(*e, "g0", Dim::acceleration, earth.g0_m_s2, false);
    earth.omega_rad_s = e->quantity_or("rotation_rate", Dim::angular_rate, earth.omega_rad_s);
    earth.flat = e->get_or<bool>("flat", false);
    earth.uniform_gravity = e->get_or<bool>("uniform_gravity", false);
  }
  if (const ConfigNode* f = node.find("profile")) {
    hste::HsteProfile& pr = out.profile;
    pr.vertical_rise_s = read_non_negative_or(*f, "vertical_rise", Dim::time, pr.vertical_rise_s);
    pr.pitch_over_s = read_non_negative_or(*f, "pitch_over", Dim::time, pr.pitch_over_s);
    pr.pitch_over_alpha_rad = read_non_negative_or(*f, "kick", Dim::angle, pr.pitch_over_alpha_rad);
    pr.inclination_rad = f->quantity_or("inclination", Dim::angle, pr.inclination_rad);
    pr.add_earth_rotation = f->get_or<bool>("earth_rotation", pr.add_earth_rotation);
  }
  const ConfigNode& t =
      node.at("target", "the end conditions {altitude, speed, flight_path_angle}");
  out.altitude_m = read_non_negative(t, "altitude", Dim::length);
  if (t.has("speed")) out.speed_m_s = read_non_negative(t, "speed", Dim::speed, false);
  out.flight_path_rad = t.quantity_or("flight_path_angle", Dim::angle, 0.0);
  if (const ConfigNode* s = node.find("search")) {
    out.initial_step_m_s =
        read_non_negative_or(*s, "initial_step", Dim::speed, out.initial_step_m_s, false);
    out.min_step_m_s = read_non_negative_or(*s, "min_step", Dim::speed, out.min_step_m_s, false);
    out.max_evaluations = s->get_or<int>("max_evaluations", out.max_evaluations);
  }
  hste::LossIterationOptions& l2 = out.level2;
  if (const ConfigNode* s = node.find("level2")) {
    l2.max_iterations = s->get_or<int>("max_iterations", l2.max_iterations);
    l2.mass_tol_kg = read_non_negative_or(*s, "mass_tolerance", Dim::mass, l2.mass_tol_kg, false);
    l2.control_tol =
        read_non_negative_or(*s, "control_tolerance", Dim::dimensionless, l2.control_tol, false);
    l2.sample_step_s = read_non_negative_or(*s, "sample_step", Dim::time, l2.sample_step_s, false);
  }
  return out;
}

// ---- Writing ------------------------------------------------------------------------------

std::string status_name(staging::StagingStatus s) {
  switch (s) {
    case staging::StagingStatus::optimal:
      return "optimal";
    case staging::StagingStatus::infeasible_velocity:
      return "infeasible_velocity";
    case staging::StagingStatus::stage_not_useful:
      return "stage_not_useful";
    case staging::StagingStatus::not_converged:
      return "not_converged";
  }
  return "not_converged";
}

std::string num(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string();
}

constexpr const char* k_sizing_header =
    "stage,delta_v [m/s],mass_ratio [-],payload_fraction [-],payload_ratio [-],"
    "initial_mass [kg],stage_mass [kg],propellant [kg],structure [kg]";
constexpr const char* k_losses_header =
    ",ignition [s],burnout [s],burn_time_eq56 [s],velocity_gain [m/s],gravity_loss [m/s],"
    "drag_loss [m/s],steering_loss [m/s],n_loss [-],q_loss [kg/m^2],mu_bar [-],"
    "burnout_mass_flow [kg/s]";

std::string sizing_row(std::size_t i, const staging::StageSizing& s) {
  return fmt::format("{},{},{},{},{},{},{},{},{}", i + 1, num(s.delta_v_m_s), num(s.mass_ratio),
                     num(s.payload_fraction), num(s.payload_ratio), num(s.initial_mass_kg),
                     num(s.stage_mass_kg), num(s.propellant_kg), num(s.structure_kg));
}

json sizing_json(const staging::StageSizing& s) {
  return {{"delta_v_m_s", s.delta_v_m_s},           {"mass_ratio", s.mass_ratio},
          {"payload_fraction", s.payload_fraction}, {"payload_ratio", s.payload_ratio},
          {"initial_mass_kg", s.initial_mass_kg},   {"stage_mass_kg", s.stage_mass_kg},
          {"propellant_kg", s.propellant_kg},       {"structure_kg", s.structure_kg}};
}

json staging_json(const staging::StagingResult& r) {
  json stages = json::array();
  for (const staging::StageSizing& s : r.stages) stages.push_back(sizing_json(s));
  return {{"status", status_name(r.status)},
          {"message", r.message},
          {"liftoff_mass_kg", r.liftoff_mass_kg},
          {"growth_factor", r.growth_factor},
          {"structure_mass_kg", r.structure_mass_kg},
          {"propellant_mass_kg", r.propellant_mass_kg},
          {"max_ideal_velocity_m_s", r.max_ideal_velocity_m_s},
          {"multiplier", r.multiplier},
          {"stages", stages}};
}

/// Opens `dir / name` for writing; throws InputError (key "out_dir") if it cannot.
std::ofstream open_output(const fs::path& dir, const char* name) {
  std::ofstream out(dir / name);
  if (!out) throw InputError("out_dir", "cannot write " + (dir / name).string());
  return out;
}

void write_level1_staging(const fs::path& dir, const staging::StagingResult& r) {
  std::ofstream out = open_output(dir, "staging.csv");
  out << k_sizing_header << "\n";
  for (std::size_t i = 0; i < r.stages.size(); ++i) out << sizing_row(i, r.stages[i]) << "\n";
}

json trajectory_json(const hste::HsteNewtonResult& t) {
  const hste::HsteState& f = t.flight.final;
  return {{"converged", t.converged},
          {"message", t.message},
          {"newton_iterations", t.iterations},
          {"propellant_fraction", t.controls.last_stage_propellant_fraction},
          {"tan_a", t.controls.tan_a},
          {"b_per_s", t.controls.b_per_s},
          {"final",
           {{"t_s", f.t_s},
            {"speed_m_s", f.speed_m_s},
            {"altitude_m", f.altitude_m},
            {"flight_path_rad", f.flight_path_rad},
            {"mass_kg", f.mass_kg}}}};
}

json files_json(const fs::path& dir, bool history) {
  json files = {{"staging", (dir / "staging.csv").string()}};
  if (history) files["history"] = (dir / "sizing_history.csv").string();
  return files;
}

const char* objective_name(hste::StudyObjective o) {
  return o == hste::StudyObjective::min_structure_mass ? "min_structure_mass" : "min_liftoff_mass";
}

/// The summary fields shared by every outcome.
json summary(const std::string& status, const std::string& message, const hste::SizingStudy& s) {
  return {{"status", status},
          {"message", message},
          {"level", s.level},
          {"objective", objective_name(s.objective)},
          {"payload_kg", s.staging.payload_kg},
          {"ideal_velocity_m_s", s.staging.ideal_velocity_m_s}};
}

void put_totals(json& j, const staging::StagingResult& r) {
  j["liftoff_mass_kg"] = r.liftoff_mass_kg;
  j["growth_factor"] = r.growth_factor;
  j["structure_mass_kg"] = r.structure_mass_kg;
  j["propellant_mass_kg"] = r.propellant_mass_kg;
  j["stages"] = staging_json(r)["stages"];
}

// ---- Level 1 with a trajectory ------------------------------------------------------------

json write_discrete_sizing(const hste::SizingResult& s, const fs::path& dir, std::ostream& log,
                           json j) {
  {
    std::ofstream out = open_output(dir, "sizing_history.csv");
    out << "iteration,ideal_velocity [m/s],liftoff_mass [kg],newton_converged,"
           "propellant_fraction [-],feasible\n";
    for (std::size_t k = 0; k < s.history.size(); ++k) {
      const hste::SizingIteration& it = s.history[k];
      out << fmt::format("{},{},{},{},{},{}\n", k + 1, num(it.ideal_velocity_m_s),
                         num(it.liftoff_mass_kg), int{it.newton_converged},
                         num(it.propellant_fraction), int{it.feasible});
      log << fmt::format("sizing {:3d}: V_id {:.1f} m/s, lift-off {:.1f} kg, P_n {:.6f}, {}\n",
                         k + 1, it.ideal_velocity_m_s, it.liftoff_mass_kg, it.propellant_fraction,
                         it.feasible ? "feasible" : "infeasible");
    }
  }
  write_level1_staging(dir, s.staging);
  j["status"] = s.converged ? "optimal" : "not_converged";
  j["message"] = s.message;
  put_totals(j, s.staging);
  j["sized_ideal_velocity_m_s"] = s.best.ideal_velocity_m_s;
  j["trajectory"] = trajectory_json(s.trajectory);
  j["evaluations"] = s.history.size();
  j["files"] = files_json(dir, true);
  return j;
}

// ---- Level 2 ----------------------------------------------------------------------------------

void write_level2(const fs::path& dir, const hste::LossIterationResult& r, std::size_t n) {
  {
    std::ofstream out = open_output(dir, "staging.csv");
    out << k_sizing_header << k_losses_header << "\n";
    for (std::size_t i = 0; i < r.staging.stages.size(); ++i) {
      const hste::LossStageSizing& s = r.staging.stages[i];
      out << sizing_row(i, s.sizing)
          << fmt::format(",{},{},{},{},{},{},{},{},{},{},{}\n", num(s.ignition_s), num(s.burnout_s),
                         num(s.burn_time_eq56_s), num(s.velocity_gain_m_s), num(s.gravity_loss_m_s),
                         num(s.drag_loss_m_s), num(s.steering_loss_m_s), num(s.n_loss),
                         num(s.q_loss_kg_m2), num(s.mu_bar), num(s.burnout_mass_flow_kg_s));
    }
  }
  std::ofstream out = open_output(dir, "sizing_history.csv");
  out << "iteration,liftoff_mass [kg],payload_ratio [-]";
  for (std::size_t j = 0; j < n; ++j) out << ",stage" << j + 1 << "_mass [kg]";
  out << ",propellant_fraction [-],tan_a [-],b [1/s],newton_converged,mass_change [kg],"
         "control_change [-]\n";
  for (const hste::LossIteration& it : r.history) {
    out << it.iteration << "," << num(it.liftoff_mass_kg) << "," << num(it.payload_ratio);
    for (double m : it.stage_mass_kg) out << "," << num(m);
    out << fmt::format(",{},{},{},{},{},{}\n", num(it.controls.last_stage_propellant_fraction),
                       num(it.controls.tan_a), num(it.controls.b_per_s), int{it.newton_converged},
                       num(it.mass_change_kg), num(it.control_change));
  }
}

json write_losses(const hste::LossIterationResult& r, std::size_t stage_count, const fs::path& dir,
                  std::ostream& log, json j) {
  for (const hste::LossIteration& it : r.history) {
    log << fmt::format(
        "level 2 {:3d}: lift-off {:.3f} kg, P_n {:.7f}, mass change {:.3g} kg, control change "
        "{:.3g}\n",
        it.iteration, it.liftoff_mass_kg, it.controls.last_stage_propellant_fraction,
        it.mass_change_kg, it.control_change);
  }
  write_level2(dir, r, stage_count);
  const hste::LossStagingResult& s = r.staging;
  j["status"] = r.converged ? "optimal"
                            : (s.status != staging::StagingStatus::optimal ? status_name(s.status)
                                                                           : "not_converged");
  j["message"] = r.message;
  j["liftoff_mass_kg"] = s.liftoff_mass_kg;
  j["growth_factor"] = s.growth_factor;
  j["payload_ratio"] = s.payload_ratio;
  j["structure_mass_kg"] = s.structure_mass_kg;
  j["propellant_mass_kg"] = s.propellant_mass_kg;
  j["total_velocity_m_s"] = s.total_velocity_m_s;
  j["multiplier_s_m"] = s.multiplier_s_m;
  json stages = json::array();
  for (const hste::LossStageSizing& st : s.stages) {
    json e = sizing_json(st.sizing);
    e["ignition_s"] = st.ignition_s;
    e["burnout_s"] = st.burnout_s;
    e["burn_time_eq56_s"] = st.burn_time_eq56_s;
    e["velocity_gain_m_s"] = st.velocity_gain_m_s;
    e["gravity_loss_m_s"] = st.gravity_loss_m_s;
    e["drag_loss_m_s"] = st.drag_loss_m_s;
    e["steering_loss_m_s"] = st.steering_loss_m_s;
    e["n_loss"] = st.n_loss;
    e["q_loss_kg_m2"] = st.q_loss_kg_m2;
    e["mu_bar"] = st.mu_bar;
    stages.push_back(e);
  }
  j["stages"] = stages;
  j["iterations"] = r.history.size();
  j["level1"] = {{"converged", r.level1.converged},
                 {"liftoff_mass_kg", r.level1.staging.liftoff_mass_kg},
                 {"ideal_velocity_m_s", r.level1.best.ideal_velocity_m_s}};
  j["trajectory"] = trajectory_json(r.trajectory);
  j["files"] = files_json(dir, true);
  return j;
}

}  // namespace

hste::SizingStudy read_sizing_study(const ConfigNode& node, int level) {
  hste::SizingStudy study;
  study.level = level;
  if (const ConfigNode* o = node.find("objective")) {
    study.objective = o->as_one_of({"min_liftoff_mass", "min_structure_mass"}) == "min_liftoff_mass"
                          ? hste::StudyObjective::min_liftoff_mass
                          : hste::StudyObjective::min_structure_mass;
  }
  study.staging.payload_kg = read_non_negative(node, "payload", Dim::mass, false);
  study.staging.ideal_velocity_m_s = read_non_negative(node, "ideal_velocity", Dim::speed, false);
  const ConfigNode& stages = node.at("stages", "a list of stages, bottom first");
  if (!stages.is_sequence() || stages.size() == 0) {
    fail_at(stages, "expected a non-empty list of stages, bottom first");
  }
  for (const ConfigNode& s : stages.items()) study.staging.stages.push_back(read_stage(s));
  if (const ConfigNode* trajectory = node.find("trajectory")) {
    study.trajectory = read_trajectory(*trajectory, study.staging.stages);
  }
  return study;
}

json write_sizing_study(const hste::SizingStudy& study, const hste::SizingStudyResult& result,
                        const fs::path& out_dir, std::ostream& log) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError("out_dir", "cannot create " + out_dir.string() + ": " + ec.message());

  const staging::StagingResult& analytic = result.analytic;
  json j = summary(status_name(analytic.status), analytic.message, study);
  j["analytic"] = staging_json(analytic);
  log << fmt::format("analytic staging ({}): {}, lift-off {:.3f} kg\n",
                     objective_name(study.objective), status_name(analytic.status),
                     analytic.liftoff_mass_kg);
  if (result.discrete) return write_discrete_sizing(*result.discrete, out_dir, log, j);
  if (result.losses) {
    return write_losses(*result.losses, study.staging.stages.size(), out_dir, log, j);
  }
  write_level1_staging(out_dir, analytic);
  put_totals(j, analytic);
  j["multiplier"] = analytic.multiplier;
  j["files"] = files_json(out_dir, false);
  return j;
}

}  // namespace simspace::io

#include "simspace/io/run_outputs.hpp"

#include <fmt/core.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::io {
namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

/// The columns a summary shows for each event state.
constexpr const char* k_state_columns[] = {"altitude",
                                           "latitude",
                                           "longitude",
                                           "downrange",
                                           "v_inertial",
                                           "v_relative",
                                           "gamma_inertial",
                                           "gamma_relative",
                                           "heading",
                                           "mach",
                                           "qbar",
                                           "mass",
                                           "thrust",
                                           "propellant",
                                           "perigee_altitude",
                                           "apogee_altitude",
                                           "orbit_i"};

/// The column `name` of a row (SI) in its written unit.
double written(const std::vector<double>& row, std::string_view name) {
  const std::size_t k = sim::column_index(name);
  return sim::trajectory_columns()[k].written(row[k]);
}

nlohmann::json state_json(const std::vector<double>& row) {
  nlohmann::json j = nlohmann::json::object();
  for (const char* name : k_state_columns) {
    const std::string_view unit = sim::trajectory_columns()[sim::column_index(name)].written_unit;
    j[fmt::format("{}_{}", name, unit == "1" ? "" : std::string(unit))] =
        number_or_null(written(row, name));
  }
  return j;
}

/// Maximum of a column over the rows (compared in its written unit), with its time and phase.
nlohmann::json maximum(const sim::Trajectory& tr, const char* name, bool absolute) {
  double best = -std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t i = 0; i < tr.rows.size(); ++i) {
    const double w = written(tr.rows[i], name);
    const double v = absolute ? std::abs(w) : w;
    if (std::isfinite(v) && v > best) {
      best = v;
      at = i;
    }
  }
  if (tr.rows.empty() || !std::isfinite(best)) return nullptr;
  return {{"value", best},
          {"unit", std::string(sim::trajectory_columns()[sim::column_index(name)].written_unit)},
          {"t_s", written(tr.rows[at], "t")},
          {"phase", tr.phase_names.at(tr.phase_of_row[at])}};
}

/// Writes `path` through a temporary file renamed into place: a reader never sees half a
/// file, and a write that fails (a full disk, an exception of `write`) removes the temporary
/// file before the error goes on, so that nothing that looks like an output is left behind.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  try {
    {
      std::ofstream out(tmp);
      if (!out) throw InputError(SourceLocation{path.string(), 0, ""}, "cannot write the file");
      write(out);
      out.flush();
      if (!out) throw InputError(SourceLocation{path.string(), 0, ""}, "error while writing");
    }
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

/// impacts.csv (parts flown), ground_track.geojson and ground_track.kml (`ground_track`).
void write_range_safety_files(const std::filesystem::path& dir,
                              const sim::MissionConfig& mission, const sim::RunResult& result,
                              const safety::RangeSafetyResult& rs, bool ground_track,
                              OutputFiles& files) {
  if (!rs.impacts.empty()) {
    files.range_safety.push_back(dir / "impacts.csv");
    write_atomically(files.range_safety.back(),
                     [&](std::ostream& out) { write_impacts_csv(rs, out); });
  }
  if (!ground_track) return;
  files.range_safety.push_back(dir / "ground_track.geojson");
  write_atomically(files.range_safety.back(), [&](std::ostream& out) {
    out << json_text(ground_track_geojson(mission, result.trajectory, rs)) << "\n";
  });
  files.range_safety.push_back(dir / "ground_track.kml");
  write_atomically(files.range_safety.back(), [&](std::ostream& out) {
    write_ground_track_kml(mission, result.trajectory, rs, out);
  });
}

/// The velocity losses of each phase and their sum (sim/velocity_losses.hpp) [m/s].
nlohmann::json losses_json(const std::vector<sim::VelocityLosses>& phases) {
  nlohmann::json list = nlohmann::json::array();
  sim::VelocityLosses total;
  total.phase = "total";
  for (const sim::VelocityLosses& l : phases) {
    list.push_back({{"phase", l.phase},
                    {"ideal_m_s", l.ideal_m_s},
                    {"gravity_m_s", l.gravity_m_s},
                    {"drag_m_s", l.drag_m_s},
                    {"steering_m_s", l.steering_m_s},
                    {"pressure_m_s", l.pressure_m_s},
                    {"inertial_speed_change_m_s", l.inertial_speed_change_m_s}});
    total.ideal_m_s += l.ideal_m_s;
    total.gravity_m_s += l.gravity_m_s;
    total.drag_m_s += l.drag_m_s;
    total.steering_m_s += l.steering_m_s;
    total.pressure_m_s += l.pressure_m_s;
  }
  return {{"phases", list},
          {"total", {{"ideal_m_s", total.ideal_m_s},
                     {"gravity_m_s", total.gravity_m_s},
                     {"drag_m_s", total.drag_m_s},
                     {"steering_m_s", total.steering_m_s},
                     {"pressure_m_s", total.pressure_m_s}}}};
}

/// What each motor delivers as the run used it: a solid motor's vacuum impulse, mean vacuum
/// Isp and burn time (a thrust_shape scaled to its Isp reports them here), a liquid engine's
/// vacuum thrust, Isp and full mass flow (thrust_scale applied).
nlohmann::json motors_json(const vehicle::Vehicle& veh) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    const vehicle::Motor& m = veh.motor(i);
    nlohmann::json e = {{"name", m.name()}, {"vacuum_isp_s", m.vacuum_isp_s()}};
    if (const vehicle::SolidMotor* solid = m.solid()) {
      e["type"] = "solid";
      e["vacuum_total_impulse_Ns"] = solid->vacuum_total_impulse_Ns();
      e["burn_time_s"] = solid->burn_time_s();
      e["thrust_scale"] = solid->config().thrust_scale;
    } else {
      const vehicle::LiquidMotor& liquid = *m.liquid();
      e["type"] = "liquid";
      e["vacuum_thrust_N"] = liquid.config().vacuum_thrust_N;
      e["mass_flow_kg_s"] = liquid.full_mass_flow_kg_s();
      e["thrust_scale"] = liquid.config().thrust_scale;
    }
    list.push_back(std::move(e));
  }
  return list;
}

}  // namespace

std::string json_text(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

void write_trajectory_csv(const sim::Trajectory& trajectory, std::ostream& out,
                          std::span<const ExtraColumn> extra) {
  const auto cols = sim::trajectory_columns();
  // %.10g (as printf), formatted in place: the file has ~100 numbers per row.
  std::array<char, 32> text{};
  auto write_number = [&](double value) {
    const auto r = std::to_chars(text.data(), text.data() + text.size(), value,
                                 std::chars_format::general, 10);
    out.write(text.data(), r.ptr - text.data());
  };
  for (std::size_t k = 0; k < cols.size(); ++k) {
    out << cols[k].name << " [" << cols[k].written_unit << "]";
    out << (k == 0 ? ",phase," : (k + 1 < cols.size() ? "," : ""));
  }
  for (const ExtraColumn& c : extra) out << "," << c.name << " [" << c.written_unit << "]";
  out << "\n";
  for (std::size_t i = 0; i < trajectory.rows.size(); ++i) {
    const auto& row = trajectory.rows[i];
    for (std::size_t k = 0; k < row.size(); ++k) {
      const double value = cols[k].written(row[k]);
      if (std::isfinite(value)) write_number(value);
      if (k == 0) out << "," << trajectory.phase_names.at(trajectory.phase_of_row[i]);
      if (k + 1 < row.size()) out << ",";
    }
    for (const ExtraColumn& c : extra) {
      out << ",";
      const double value = i < c.values_si.size() ? c.values_si[i] / c.written_unit_si
                                                : std::numeric_limits<double>::quiet_NaN();
      if (std::isfinite(value)) write_number(value);
    }
    out << "\n";
  }
}

nlohmann::json run_summary(const sim::MissionConfig& mission, const sim::RunResult& result,
                           const safety::RangeSafetyResult* safety) {
  nlohmann::json j;
  j["mission"] = mission.name;
  j["dof"] = mission.simulation.dof == sim::Dof::six ? 6 : 3;
  j["status"] = sim::to_string(result.status);
  j["stop_reason"] = sim::to_string(result.reason);
  j["stop_phase"] = result.stop_phase < mission.phases.size()
                        ? nlohmann::json(mission.phases[result.stop_phase].name)
                        : nlohmann::json(nullptr);
  j["message"] = result.message;
  j["final_time_s"] = result.final_time_s;
  nlohmann::json events = nlohmann::json::array();
  nlohmann::json burnouts = nlohmann::json::array();
  for (const auto& e : result.events) {
    nlohmann::json ev = {{"phase", e.phase},       {"event", e.name},
                         {"kind", sim::to_string(e.kind)}, {"ends_phase", e.ends_phase},
                         {"t_s", e.t_s},           {"state", state_json(e.sample)}};
    if (e.kind == sim::EventKind::burnout) burnouts.push_back(ev);
    events.push_back(std::move(ev));
  }
  j["events"] = events;
  j["burnouts"] = burnouts;
  const sim::Trajectory& tr = result.trajectory;
  j["maxima"] = {{"dynamic_pressure", maximum(tr, "qbar", false)},
                 {"q_alpha", maximum(tr, "q_alpha", false)},
                 {"axial_load_factor", maximum(tr, "axial_load_factor", true)},
                 {"load_factor", maximum(tr, "load_factor", false)},
                 {"mach", maximum(tr, "mach", false)},
                 {"altitude", maximum(tr, "altitude", false)}};
  if (!tr.rows.empty()) {
    const auto& last = tr.rows.back();
    auto col = [&](const char* name) { return number_or_null(written(last, name)); };
    j["final_state"] = state_json(last);
    j["final_orbit"] = {{"semi_major_axis_m", col("orbit_a")},
                        {"eccentricity", col("orbit_e")},
                        {"inclination_deg", col("orbit_i")},
                        {"raan_deg", col("orbit_raan")},
                        {"arg_perigee_deg", col("orbit_argp")},
                        {"true_anomaly_deg", col("orbit_nu")},
                        {"perigee_altitude_m", col("perigee_altitude")},
                        {"apogee_altitude_m", col("apogee_altitude")}};
  }
  nlohmann::json prop = nlohmann::json::object();
  const auto& veh = *mission.vehicle;
  for (std::size_t i = 0; i < result.propellant_left_kg.size() && i < veh.tank_count(); ++i) {
    prop[veh.stage(i).name] = result.propellant_left_kg[i];
  }
  j["propellant_left_kg"] = prop;
  j["motors"] = motors_json(veh);
  j["velocity_losses"] = losses_json(result.velocity_losses);
  j["performance"] = {{"wall_time_s", result.wall_time_s},
                      {"rhs_evaluations", result.rhs_evaluations},
                      {"steps", result.steps},
                      {"output_rows", tr.rows.size()}};
  if (safety != nullptr) {
    j["impacts"] = impacts_json(*safety);
    j["range_safety"] = range_safety_json(*safety);
  }
  return j;
}

void prepare_output_dir(const std::filesystem::path& dir, const std::string& option) {
  const SourceLocation where{"<command line>", 0, option};
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(where, "cannot create the output folder " + dir.string() + ": " + ec.message());
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(where, dir.string() + " is not a folder");
  }
  const std::filesystem::path probe = dir / ".simspace-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw InputError(where, "cannot write into the output folder " + dir.string());
  }
  std::filesystem::remove(probe, ec);
}

OutputFiles write_run_outputs(const std::filesystem::path& dir, const sim::MissionConfig& mission,
                              const sim::RunResult& result,
                              const safety::RangeSafetyResult* safety, bool ground_track) {
  std::filesystem::create_directories(dir);
  const bool failed = result.status == sim::RunStatus::failed;
  OutputFiles files{dir / (failed ? "trajectory.partial.csv" : "trajectory.csv"),
                    dir / "summary.json", {}};
  // A failed run must not leave an earlier complete trajectory beside its summary.
  if (failed) std::filesystem::remove(dir / "trajectory.csv");
  const std::vector<ExtraColumn> extra =
      safety != nullptr ? iip_columns(*safety) : std::vector<ExtraColumn>{};
  write_atomically(files.trajectory, [&](std::ostream& out) {
    write_trajectory_csv(result.trajectory, out, extra);
  });
  write_atomically(files.summary, [&](std::ostream& out) {
    out << json_text(run_summary(mission, result, safety)) << "\n";
  });
  if (safety != nullptr) write_range_safety_files(dir, mission, result, *safety, ground_track, files);
  return files;
}

}  // namespace simspace::io

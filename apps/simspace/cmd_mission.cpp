/// `simspace run`, `simspace plan` and `simspace check`: a mission file from load to outputs.

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "progress_line.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/range_safety_outputs.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/report/html_report.hpp"
#include "simspace/safety/range_safety.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::app {
namespace {

struct MissionOptions {
  std::string file;
  std::vector<std::string> overrides;
  int dof = 0;  // 0: as the file says
  std::string out_dir;
  bool quiet = false;
  bool report = false;    ///< also write report.html into the output folder
  bool progress = false;  ///< a progress bar on stderr (a terminal, without -q)
};

/// The --set assignments of `o`, with --dof as one more.
std::vector<std::string> overrides_of(const MissionOptions& o) {
  std::vector<std::string> overrides = o.overrides;
  if (o.dof != 0) overrides.push_back(fmt::format("simulation.dof={}", o.dof));
  return overrides;
}

std::shared_ptr<const sim::MissionConfig> load(const MissionOptions& o) {
  return io::load_mission(o.file, overrides_of(o));
}

/// Says on stderr (also with -q) why a run did not complete; returns its exit status
/// (docs/outputs.md, "Exit status").
int report_status(const sim::RunResult& result) {
  switch (result.status) {
    case sim::RunStatus::completed:
      return 0;
    case sim::RunStatus::incomplete:
      fmt::print(stderr, "simspace: mission not completed ({}): {}\n", sim::to_string(result.reason),
                 result.message);
      return k_exit_incomplete;
    case sim::RunStatus::failed:
      fmt::print(stderr, "simspace: error: the run failed: {}\n", result.message);
      return 1;
  }
  return 1;
}

std::string fmt_or_dash(double v, const char* spec) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : "-";
}

void print_report(const sim::MissionConfig& m, const sim::RunResult& r,
                  const io::OutputFiles& files) {
  fmt::print("{} ({}-DOF): {}\n", m.name, m.simulation.dof == sim::Dof::six ? 6 : 3, r.message);
  const std::size_t k_alt = sim::column_index("altitude");
  const std::size_t k_vi = sim::column_index("v_inertial");
  const std::size_t k_mass = sim::column_index("mass");
  const auto deg = [](const std::vector<double>& row, const char* column) {
    const std::size_t k = sim::column_index(column);
    return sim::trajectory_columns()[k].written(row[k]);  // rad -> deg
  };
  fmt::print("\n{:<20} {:<28} {:>10} {:>12} {:>11} {:>9} {:>11}\n", "phase", "event", "t [s]",
             "alt [km]", "v_i [m/s]", "gam [deg]", "mass [kg]");
  for (const auto& e : r.events) {
    fmt::print("{:<20.20} {:<28.28} {:>10.3f} {:>12.3f} {:>11.2f} {:>9.3f} {:>11.2f}\n", e.phase,
               e.name, e.t_s, e.sample[k_alt] / 1000.0, e.sample[k_vi],
               deg(e.sample, "gamma_inertial"), e.sample[k_mass]);
  }
  if (!r.trajectory.rows.empty()) {
    const auto& last = r.trajectory.rows.back();
    const double hp = last[sim::column_index("perigee_altitude")];
    const double ha = last[sim::column_index("apogee_altitude")];
    const double inc = deg(last, "orbit_i");
    fmt::print("\nfinal osculating orbit{}: perigee {} km, apogee {} km, inclination {} deg\n",
               hp < 0 ? " (suborbital)" : "", fmt_or_dash(hp / 1000.0, "{:.2f}"),
               fmt_or_dash(ha / 1000.0, "{:.2f}"), fmt_or_dash(inc, "{:.3f}"));
  }
  fmt::print("{} steps, {} right-hand-side evaluations, {:.3f} s wall time\n", r.steps,
             r.rhs_evaluations, r.wall_time_s);
  fmt::print("outputs: {}\n         {}\n", files.trajectory.string(), files.summary.string());
  for (const std::filesystem::path& f : files.range_safety) fmt::print("         {}\n", f.string());
}

/// The output folder of a run: -o, or out/<mission file name>.
std::filesystem::path output_dir(const MissionOptions& o) {
  return o.out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(o.file).stem()
                           : std::filesystem::path(o.out_dir);
}

/// The impact of every jettisoned part, one line each.
void print_impacts(const safety::RangeSafetyResult& rs) {
  if (rs.impacts.empty()) return;
  fmt::print("\n{:<20} {:>10} {:>10} {:>11} {:>12} {:>10} {:>11}\n", "part", "sep. [s]",
             "impact [s]", "lat [deg]", "lon [deg]", "range [km]", "speed [m/s]");
  for (const safety::PartImpact& p : rs.impacts) {
    const safety::ImpactPoint& i = p.impact;
    fmt::print("{:<20.20} {:>10.2f} {:>10} {:>11} {:>12} {:>10} {:>11}\n", p.part,
               p.separation_time_s, fmt_or_dash(i.impact_time_s, "{:.2f}"),
               fmt_or_dash(i.latitude_rad / constants::k_deg, "{:.4f}"),
               fmt_or_dash(i.longitude_rad / constants::k_deg, "{:.4f}"),
               fmt_or_dash(i.range_m / 1000.0, "{:.1f}"), fmt_or_dash(i.speed_m_s, "{:.1f}"));
  }
}

/// Each zone's margin and the expected casualties, one line each.
void print_zones(const safety::RangeSafetyResult& rs) {
  if (!rs.zones.margins.empty()) fmt::print("\n");
  for (const auto& m : rs.zones.margins) {
    fmt::print("zone {:<20.20} {:<9} margin {} km\n", m.zone, m.kind,
               fmt_or_dash(m.margin_m / 1000.0, "{:.3f}"));
  }
  if (rs.casualties) {
    fmt::print("expected casualties {:.3g} (limit {:.0e}: {})\n", rs.casualties->total,
               rs.casualties->limit, rs.casualties->within_limit() ? "within" : "EXCEEDED");
  }
}

int run(const MissionOptions& o) {
  const io::ConfigNode root = io::load_config(o.file, overrides_of(o));
  const io::MissionBuild build = io::build_mission_parts(root);
  const std::shared_ptr<const sim::MissionConfig> mission = build.mission;
  const safety::RangeSafetyConfig& safety_config = build.range_safety;
  const std::filesystem::path dir = output_dir(o);
  io::prepare_output_dir(dir, "-o");
  ProgressLine progress(ProgressLine::wanted(o.progress, o.quiet));
  sim::RunOptions options;
  const std::size_t k_alt = sim::column_index("altitude");
  const std::size_t k_v = sim::column_index("v_inertial");
  options.progress = [&](double t, std::size_t phase, const std::vector<double>& row) {
    // The phases flown so far: how far the mission is, whatever its phases' lengths.
    const double fraction = static_cast<double>(phase) / static_cast<double>(mission->phases.size());
    progress.update(fraction, fmt::format("t {:7.1f} s {:<16.16} h {:7.1f} km v {:6.0f} m/s", t,
                                          mission->phases.at(phase).name, row[k_alt] / 1000.0,
                                          row[k_v]));
  };
  const io::MissionFlight flight = io::fly_mission(build, options);
  progress.clear();
  const sim::RunResult& result = flight.result;
  const safety::RangeSafetyResult& rs = flight.safety;
  const io::OutputFiles files = io::write_run_outputs(
      dir, *mission, result, safety_config.enabled ? &rs : nullptr, safety_config.ground_track);
  if (!o.quiet) {
    print_report(*mission, result, files);
    print_impacts(rs);
    print_zones(rs);
  }
  if (o.report) {
    const std::filesystem::path page = report::write_report(dir);
    if (!o.quiet) fmt::print("         {}\n", page.string());
  }
  // Zone violations and a casualty expectation above its limit are findings of the analysis,
  // not failures of the flight: always on stderr, the exit status stays the flight's.
  for (const std::string& finding : io::range_safety_findings(rs)) {
    fmt::print(stderr, "simspace: range safety: {}\n", finding);
  }
  return report_status(result);
}

void add_common(CLI::App* cmd, MissionOptions& o) {
  cmd->add_option("mission", o.file, "Mission file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", o.overrides, "Override a key: --set launch.azimuth='140 deg'");
  cmd->add_option("--dof", o.dof, "Degrees of freedom, overriding simulation.dof")
      ->check(CLI::IsMember({3, 6}));
}

}  // namespace

void register_mission_commands(CLI::App& app, int& exit_code) {
  auto run_opts = std::make_shared<MissionOptions>();
  CLI::App* run_cmd = app.add_subcommand("run", "Fly a mission and write its outputs");
  add_common(run_cmd, *run_opts);
  run_cmd->add_option("-o,--output", run_opts->out_dir, "Output folder (default out/<mission>)");
  run_cmd->add_flag("-q,--quiet", run_opts->quiet, "Print nothing but errors");
  run_cmd->add_flag("--progress", run_opts->progress,
                    "A progress bar on stderr while flying (on a terminal, without -q)");
  run_cmd->add_flag("--report", run_opts->report,
                    "Also write report.html into the output folder (simspace report)");
  run_cmd->callback([run_opts, &exit_code] { exit_code = run(*run_opts); });

  auto plan_opts = std::make_shared<MissionOptions>();
  CLI::App* plan_cmd = app.add_subcommand(
      "plan", "Show the phases, their buckets, block order, initial values needed and loops");
  add_common(plan_cmd, *plan_opts);
  plan_cmd->callback([plan_opts] {
    const sim::FlightModel model(load(*plan_opts));
    fmt::print("{}", sim::describe_plan(model));
  });

  auto check_opts = std::make_shared<MissionOptions>();
  CLI::App* check_cmd = app.add_subcommand(
      "check", "Validate a mission, problem or requirements file without flying it");
  add_common(check_cmd, *check_opts);
  check_cmd->callback([check_opts] {
    // Read once: a problem file is checked by check_problem, a mission built from this tree.
    const io::ConfigNode root = io::load_config(check_opts->file, overrides_of(*check_opts));
    if (is_requirements(root)) {
      fmt::print("{}: ok ({})\n", check_opts->file, check_requirements(check_opts->file));
      return;
    }
    if (is_problem(root)) {
      fmt::print("{}: ok ({})\n", check_opts->file, check_problem(check_opts->file));
      return;
    }
    const std::shared_ptr<const sim::MissionConfig> mission = io::build_mission(root);
    const sim::FlightModel model(mission);
    (void)sim::describe_plan(model);  // builds and orders every phase's blocks
    fmt::print("{}: ok ({} phases, {} stages, {}-DOF)\n", check_opts->file, mission->phases.size(),
               mission->vehicle->stage_count(), model.six_dof() ? 6 : 3);
  });
}

}  // namespace simspace::app

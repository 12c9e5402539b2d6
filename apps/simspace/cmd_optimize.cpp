/// `simspace optimize PROBLEM.yaml --level 1|2 [-o DIR]`: the two lower levels of the paper's
/// optimisation hierarchy (§3.1-3.2, docs/optimization.md).
///
/// Level 1 runs a problem's `staging:` section (analytic staging, HSTE trajectory, discrete
/// sizing). Level 2 runs the staging with losses of that section, if present, and the
/// trajectory NLP of the mission part (`mission:`, `design_variables:`, `objective:`,
/// `constraints:`, `solver:`) on the simulator.

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "progress_line.hpp"
#include "simspace/core/error.hpp"
#include "simspace/hste/sizing_study.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/io/sizing_study.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::app {
namespace {

struct OptimizeOptions {
  std::string file;
  int level = 2;
  std::string out_dir;
  bool quiet = false;
  std::vector<std::string> overrides;  ///< --set key=value on the problem file
};

void write_json(const std::filesystem::path& file, const nlohmann::json& j) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  out << io::json_text(j) << "\n";
  if (!out) throw InputError("output", "cannot write " + file.string());
}

/// The stage table of a sizing study's summary.
void print_staging(const nlohmann::json& s, bool quiet) {
  if (quiet) return;
  fmt::print("staging: {}{}\n", s.value("status", std::string("?")),
             s.value("message", std::string()).empty() ? "" : ": " + s.value("message", std::string()));
  if (!s.contains("stages") || s["stages"].empty()) return;
  fmt::print("{:>5} {:>12} {:>10} {:>14} {:>14} {:>14} {:>14}\n", "stage", "dv [m/s]", "R [-]",
             "m0 [kg]", "stage [kg]", "prop [kg]", "struct [kg]");
  int i = 1;
  for (const auto& st : s["stages"]) {
    fmt::print("{:>5} {:>12.2f} {:>10.5f} {:>14.3f} {:>14.3f} {:>14.3f} {:>14.3f}\n", i++,
               st.value("delta_v_m_s", 0.0), st.value("mass_ratio", 0.0),
               st.value("initial_mass_kg", 0.0), st.value("stage_mass_kg", 0.0),
               st.value("propellant_kg", 0.0), st.value("structure_kg", 0.0));
  }
  fmt::print("lift-off mass {:.3f} kg, structure {:.3f} kg, propellant {:.3f} kg\n",
             s.value("liftoff_mass_kg", 0.0), s.value("structure_mass_kg", 0.0),
             s.value("propellant_mass_kg", 0.0));
}

/// Prints a solved trajectory NLP: design variables, constraints, cost and output files.
void print_mission_result(const trajopt::MissionNlpResult& r, const nlohmann::json& j,
                          const std::filesystem::path& dir) {
  fmt::print("{}: {}\n", r.converged ? "converged" : "NOT converged", r.message);
  for (const auto& v : j["design_variables"]) {
    fmt::print("  {:<24} {:>16.8g} {}\n", v["name"].get<std::string>(),
               v["optimum"].get<double>(), v["unit"].get<std::string>());
  }
  for (const auto& c : j["constraints"]) {
    const double shown =
        c.contains("value") ? c["value"].get<double>() : c["extreme"].get<double>();
    fmt::print("  {:<24} {:>16.8g} {} {}\n", c["name"].get<std::string>(), shown,
               c["unit"].get<std::string>(), c["met"].get<bool>() ? "(met)" : "(NOT met)");
  }
  if (r.step_study_simulations > 0) {
    fmt::print("difference steps from a step study of {} runs:", r.step_study_simulations);
    for (const auto& v : j["design_variables"]) {
      fmt::print(" {} {:.3g} {};", v["name"].get<std::string>(),
                 v["difference_step"].get<double>(), v["unit"].get<std::string>());
    }
    fmt::print("\n");
  }
  fmt::print("{} runs ({} resumed from a phase checkpoint), {:.2f} s wall time\n", r.simulations,
             r.resumed_simulations, r.wall_time_s);
  if (r.sensitivity_runs > 0) {
    fmt::print("derivatives: {} sensitivity runs (one per gradient)\n", r.sensitivity_runs);
  }
  fmt::print("outputs: {}\n", (dir / "mission.yaml").string());
  for (const char* file : {"history.csv", "summary.json", "trajectory.csv"}) {
    fmt::print("         {}\n", (dir / file).string());
  }
}

/// Solves the trajectory NLP and writes its outputs; returns its summary.json part.
nlohmann::json solve_mission(const io::MissionProblem& mission, const OptimizeOptions& o,
                             const std::filesystem::path& dir, bool& converged) {
  if (!o.quiet) {
    fmt::print("{}: level 2 trajectory NLP, {} design variables, {} terminal and {} path "
               "constraints, {}\n",
               o.file, mission.nlp.variables.size(), mission.nlp.terminal.size(),
               mission.nlp.path.size(),
               mission.options.method == "multipliers"
                   ? "method of multipliers (inner " + mission.options.minimiser + ")"
                   : mission.options.method);
  }
  std::fflush(stdout);
  ProgressLine bar(ProgressLine::wanted(true, o.quiet));
  const double max_outer = mission.options.multipliers.max_outer;
  bar.update(0.0, "first iteration", true);
  const trajopt::MissionNlpResult r = trajopt::solve_mission_nlp(
      mission.nlp, mission.options, [&](const trajopt::MissionIterate& it) {
        if (o.quiet) return;
        bar.clear();
        // Line by line also into a file or a pipe (block-buffered by default): a solve that
        // is killed keeps its progress.
        fmt::print("{}\n", io::progress_line(mission, it));
        std::fflush(stdout);
        bar.update(it.iteration / max_outer,
                   fmt::format("outer iteration {} of at most {:.0f}, {} runs, violation {:.3g}",
                               it.iteration, max_outer, it.simulations, it.point.max_violation),
                   true);
      });
  bar.clear();
  nlohmann::json j = io::write_mission_optimisation(mission, r, dir);
  if (!o.quiet) print_mission_result(r, j, dir);
  converged = r.converged;
  if (!r.converged) fmt::print(stderr, "simspace: the optimisation did not converge: {}\n", r.message);
  return j;
}

int optimize(const OptimizeOptions& o) {
  const std::filesystem::path problem_file(o.file);
  const io::ConfigNode root = io::load_config(problem_file, o.overrides);
  const std::filesystem::path dir =
      o.out_dir.empty() ? std::filesystem::path("out") / problem_file.stem()
                        : std::filesystem::path(o.out_dir);
  const std::shared_ptr<io::MissionProblem> mission = io::read_problem(root, problem_file, o.level);
  io::prepare_output_dir(dir, "-o");
  int status = 0;
  std::ostream discard(nullptr);  // a stream without a buffer drops what it is given
  std::ostream& log = o.quiet ? discard : std::cout;
  nlohmann::json staging;
  const bool has_staging = root.has("staging");
  if (has_staging) {
    const io::ConfigNode& section = root.at("staging");
    const hste::SizingStudy study = io::read_sizing_study(section, o.level);
    // The solvers' InputErrors (keyed only) are reported at the section.
    const hste::SizingStudyResult sized =
        io::located(section, [&] { return hste::run_sizing_study(study); });
    staging = io::write_sizing_study(study, sized, dir, log);
    write_json(dir / "summary.json", staging);
    print_staging(staging, o.quiet);
    if (staging.value("status", std::string("optimal")) != "optimal") {
      fmt::print(stderr, "simspace: the staging problem has no optimal solution: {}\n",
                 staging.value("message", std::string()));
      status = 1;
    }
  }
  root.require_all_used();
  if (mission) {
    bool converged = false;
    const nlohmann::json j = solve_mission(*mission, o, dir, converged);
    if (has_staging) {
      write_json(dir / "summary.json", nlohmann::json{{"staging", staging}, {"trajectory", j}});
    }
    if (!converged) status = 1;
    if (j["flight_status"] != "completed") {
      fmt::print(stderr, "simspace: the optimum's flight does not complete its mission: {}\n",
                 j["flight_message"].get<std::string>());
      status = status == 0 ? k_exit_incomplete : status;
    }
  }
  return status;
}

}  // namespace

bool is_problem(const io::ConfigNode& root) {
  return root.is_map() && (root.has("staging") || root.has("mission"));
}

std::string check_problem(const std::filesystem::path& file) {
  const io::ConfigNode root = io::load_config(file);
  const io::ConfigNode* staging = root.find("staging");
  const bool has_mission = io::has_mission_problem(root);
  // The level `simspace optimize` runs by default, unless the file holds only what level 1 runs.
  const int level = has_mission || (staging != nullptr && staging->has("trajectory")) ? 2 : 1;
  const std::shared_ptr<io::MissionProblem> mission = io::read_problem(root, file, level);
  if (staging != nullptr) (void)io::read_sizing_study(*staging, level);
  root.require_all_used();
  std::string what = fmt::format("level {}", level);
  if (staging != nullptr) what += ": a staging section";
  if (mission) {
    what += fmt::format("{} {} design variables, {} terminal and {} path constraints, mission {}",
                        staging != nullptr ? ";" : ":", mission->nlp.variables.size(),
                        mission->nlp.terminal.size(), mission->nlp.path.size(),
                        mission->mission_file.string());
  }
  return what;
}

void register_optimize_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<OptimizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Optimise staging (level 1, 2) and the trajectory on the simulator (level 2)");
  cmd->add_option("problem", opts->file, "Problem file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--level", opts->level, "Level of the hierarchy: 1 or 2")
      ->check(CLI::IsMember({1, 2}));
  cmd->add_option("-o,--output", opts->out_dir, "Output folder (default out/<problem>)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing but errors");
  cmd->add_option("--set", opts->overrides,
                  "Override a key of the problem file: --set solver.derivatives=sensitivities");
  cmd->callback([opts, &exit_code] { exit_code = optimize(*opts); });
}

}  // namespace simspace::app

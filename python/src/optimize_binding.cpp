/// _optimize, which simspace.optimize wraps: the trajectory NLP of a problem file (level 2,
/// docs/optimization.md), solved and written as `simspace optimize --level 2` writes it.

#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace py = pybind11;

namespace simspace::python {
namespace {

/// One dict per outer iteration: iteration, runs, objective [SI], max_violation (over the
/// tolerance), values [SI] (by design variable) and constraints (terminal values [SI], then
/// path functionals).
py::list history(const io::MissionProblem& problem, const trajopt::MissionNlpResult& r) {
  py::list out;
  for (const trajopt::MissionIterate& it : r.iterations) {
    py::dict values;
    for (std::size_t i = 0; i < problem.nlp.variables.size(); ++i) {
      values[py::str(problem.nlp.variables[i].name)] = it.point.values_si.at(i);
    }
    py::dict row;
    row["iteration"] = it.iteration;
    row["runs"] = it.simulations;
    row["objective"] = it.point.objective;
    row["max_violation"] = it.point.max_violation;
    row["values"] = values;
    row["constraints"] = it.point.constraints;
    out.append(row);
  }
  return out;
}

py::dict optimize(const std::string& file, const std::string& out_dir) {
  const std::filesystem::path problem_file(file);
  const io::ConfigNode root = io::load_config(problem_file);
  if (const io::ConfigNode* staging = root.find("staging")) {
    throw InputError(staging->where(),
                     "simspace.optimize solves a problem's mission part (level "
                     "2); a staging: section is solved by `simspace optimize`");
  }
  const std::shared_ptr<io::MissionProblem> problem = io::read_problem(root, problem_file, 2);
  root.require_all_used();
  io::prepare_output_dir(out_dir, "out_dir");
  trajopt::MissionNlpResult r;
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    r = trajopt::solve_mission_nlp(problem->nlp, problem->options);
    summary = io::write_mission_optimisation(*problem, r, out_dir);
  }
  py::dict out;
  out["summary"] = to_python(summary);
  out["history"] = history(*problem, r);
  out["values"] = r.values_si;
  return out;
}

}  // namespace

void bind_optimize(py::module_& m) {
  m.def("_optimize", &optimize, py::arg("problem"), py::arg("out_dir"));
}

}  // namespace simspace::python

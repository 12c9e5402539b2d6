/// _design, which simspace.design wraps: `simspace design` (docs/design.md) from Python, the
/// requirements file designed into a vehicle and mission, its outputs written.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "simspace/design/design_job.hpp"
#include "simspace/design/requirements.hpp"
#include "simspace/io/run_outputs.hpp"

namespace py = pybind11;

namespace simspace::python {
namespace {

/// Runs the job with the GIL released; `progress` (may be None) is called with each progress
/// line, holding the GIL. Returns summary.json as a dict.
py::dict design(const std::string& file, const std::string& out_dir, const py::object& progress) {
  const design::DesignRequirements req = design::read_requirements(file);
  io::prepare_output_dir(out_dir, "out_dir");
  {
    py::gil_scoped_release release;
    (void)design::run_design(req, out_dir, [&](const std::string& line) {
      if (progress.is_none()) return;
      py::gil_scoped_acquire acquire;
      progress(line);
    });
  }
  std::ifstream in(std::filesystem::path(out_dir) / "summary.json");
  return to_python(nlohmann::json::parse(in));
}

}  // namespace

void bind_design(py::module_& m) {
  m.def("_design", &design, py::arg("requirements"), py::arg("out_dir"), py::arg("progress"));
}

}  // namespace simspace::python

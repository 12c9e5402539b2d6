/// The extension module `_simspace`, which python/simspace/__init__.py imports and wraps.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "simspace/core/version.hpp"

PYBIND11_MODULE(_simspace, m) {
  m.doc() = "simspace: launch-vehicle ascent simulation and optimisation (compiled core)";
  m.attr("__version__") = simspace::k_version;
  simspace::python::bind_errors(m);
  simspace::python::bind_mission(m);
  simspace::python::bind_optimize(m);
  simspace::python::bind_design(m);
  simspace::python::bind_atmosphere(m);
  simspace::python::bind_montecarlo(m);
}

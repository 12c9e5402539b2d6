#pragma once
/// The parts of the `simspace` Python module (python/simspace/__init__.py wraps them): each
/// function adds its classes and functions to the extension module `_simspace`.

#include <pybind11/pybind11.h>

namespace simspace::python {

/// simspace.InputError (a ValueError carrying .file, .line, .key, .message) and
/// simspace.NumericalError (a RuntimeError), and the translation of the library's exceptions.
void bind_errors(pybind11::module_& m);
/// _Mission and _Flight: a mission file loaded, its keys set and read, flown.
void bind_mission(pybind11::module_& m);
/// _optimize: a problem file's trajectory NLP solved, its outputs written.
void bind_optimize(pybind11::module_& m);
/// _design: a requirements file designed (levels 1-3), its outputs written.
void bind_design(pybind11::module_& m);
/// Atmosphere: a model by name, evaluated over an array of altitudes.
void bind_atmosphere(pybind11::module_& m);
/// _montecarlo: a campaign file flown on this process's threads, its outputs written.
void bind_montecarlo(pybind11::module_& m);

}  // namespace simspace::python

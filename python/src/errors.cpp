/// The module's exception classes and the translation of the library's errors into them.

#include <exception>
#include <stdexcept>

#include "bindings.hpp"
#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"

namespace py = pybind11;

namespace simspace::python {
namespace {

/// The classes, created once by bind_errors (owned by the module, which outlives every call).
PyObject* g_input_error = nullptr;
PyObject* g_numerical_error = nullptr;

/// Raises simspace.InputError for `e`, its location as attributes.
void raise_input_error(const InputError& e) {
  py::object error = py::reinterpret_borrow<py::object>(g_input_error)(e.what());
  const SourceLocation& where = e.where();
  error.attr("file") = where.file.empty() ? py::object(py::none()) : py::str(where.file);
  error.attr("line") = where.line > 0 ? py::object(py::int_(where.line)) : py::object(py::none());
  error.attr("key") = where.key.empty() ? py::object(py::none()) : py::str(where.key);
  error.attr("message") = py::str(e.message());
  PyErr_SetObject(g_input_error, error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "simspace.InputError",
      "Bad input: a key missing or unknown, a value out of range or of the wrong unit.\n\n"
      "Attributes: file (str or None), line (1-based int or None), key (dotted key path or "
      "None), message (what was expected).",
      PyExc_ValueError, nullptr);
  g_numerical_error = PyErr_NewExceptionWithDoc(
      "simspace.NumericalError", "A numerical failure found at run time (no location in a file).",
      PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("NumericalError", py::handle(g_numerical_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const NumericalError& e) {
      PyErr_SetString(g_numerical_error, e.what());
    } catch (const env::OutOfRange& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace simspace::python

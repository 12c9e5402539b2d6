#pragma once
/// nlohmann::json values as Python objects, so that a summary the outputs write as JSON reaches
/// Python with the same content.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace simspace::python {

/// `j` as Python: objects as dict (keys in the JSON's order), arrays as list, numbers as int or
/// float, strings as str, booleans as bool, null as None.
pybind11::object to_python(const nlohmann::json& j);

}  // namespace simspace::python

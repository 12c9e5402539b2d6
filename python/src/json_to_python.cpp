#include "json_to_python.hpp"

#include <string>

namespace py = pybind11;

namespace simspace::python {

py::object to_python(const nlohmann::json& j) {
  using value_t = nlohmann::json::value_t;
  switch (j.type()) {
    case value_t::object: {
      py::dict d;
      for (const auto& [key, value] : j.items()) d[py::str(key)] = to_python(value);
      return d;
    }
    case value_t::array: {
      py::list l;
      for (const nlohmann::json& value : j) l.append(to_python(value));
      return l;
    }
    case value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case value_t::boolean:
      return py::bool_(j.get<bool>());
    case value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case value_t::number_float:
      return py::float_(j.get<double>());
    default:  // null, discarded, binary (which the writers never produce)
      return py::none();
  }
}

}  // namespace simspace::python
